"""The FMUs under test, and what the generic tests need to know about each.

The list is the committed model descriptions (modelDescription/modelDescription.xml for
WheelRail, modelDescription/<modelIdentifier>.xml for every other FMU of src/fmus/mod.rs, which
tests/model_description.rs keeps equal to the registry). Test modules that set `EVERY_FMU = True`
run for every one of them (conftest.py parametrises the `fmu` fixture); the others are about
WheelRail.fmu alone.

FMUS gives each FMU its test data: the values the scenarios of fmu_scenarios.py and the importer
comparison use. An FMU without an entry fails test_every_fmu_has_test_data.
"""

import os
from pathlib import Path

REPO = Path(__file__).resolve().parents[2]
COMMITTED = REPO / "modelDescription"
TARGET = Path(os.environ.get("CARGO_TARGET_DIR", REPO / "target"))
if not TARGET.is_absolute():
    TARGET = REPO / TARGET
# The directory of the built FMUs, `<modelIdentifier>.fmu` (WHEELRAIL_FMU_DIR names another).
FMU_DIR = Path(os.environ.get("WHEELRAIL_FMU_DIR", TARGET / "fmu"))


def committed() -> list[str]:
    """modelIdentifiers of the committed model descriptions, WheelRail first."""
    ids = []
    for path in sorted(COMMITTED.glob("*.xml")):
        ids.append("WheelRail" if path.name == "modelDescription.xml" else path.stem)
    return sorted(ids, key=lambda i: (i != "WheelRail", i))


FMUS = {
    "WheelRail": dict(
        # Outputs compared value by value, relative to each value (the rest: relative to the
        # output's largest magnitude over the run, as several pass through zero).
        relative_outputs=["contactForce"],
        # The importers' run reaches the flat's impact (SPEC §4: about 147.4 kN at dt = 0.1 ms).
        peak=("contactForce", 140e3, 155e3),
        # Irregular sub-steps up to 0.1 ms: the peak lies between the converged 145.6 kN and
        # 147.4 kN (±1 %).
        irregular_peak=("contactForce", 144.1e3, 148.9e3),
        # The rolled distance is the (constant) speed's integral.
        distance=("distance", "speed"),
        # Parameters of a run that differs from the default (reset scenario).
        reset_parameters={"flat.depth": 0.3e-3, "suspension.damping": 120e3},
        # Parameters under which a state of the default run is foreign.
        foreign_parameters={"track.supportCount": 30},
        # Two different runs run interleaved: (parameters A, parameters B, inputs B).
        interleaved=({}, {"flat.depth": 0.35e-3, "contact.position": 0.0}, {"speed": 25.0, "staticLoad": 70e3}),
        bad_inputs=[
            ("speed", float("nan")),
            ("speed", -1.0),
            ("speed", 151.0),
            ("speed", float("inf")),
            ("staticLoad", -1.0),
            ("staticLoad", float("nan")),
            ("bogieDisplacement", float("nan")),
            ("bogieVelocity", float("-inf")),
            ("railIrregularity", 2.0),
        ],
        bad_parameters=[
            ("wheel.mass", -1.0),
            ("wheel.mass", float("nan")),
            ("pad.stiffness", 0.0),
            ("contact.position", 1.5),
            ("solver.timeStep", 0.0),
            ("flat.length", 5.0),
            ("track.elementsPerBay", 3),
            ("track.supportCount", 1),
            ("rail.beam", 7),
        ],
    ),
    "WheelRail4": dict(
        relative_outputs=["wheel[1].contactForce"],
        # Wheel 1 carries the paper's flat (SPEC §7.1: peak about 147.4 kN at dt = 0.1 ms).
        peak=("wheel[1].contactForce", 140e3, 155e3),
        irregular_peak=("wheel[1].contactForce", 144.1e3, 148.9e3),
        distance=("distance", "speed"),
        reset_parameters={"wheel[1].flat.depth": 0.3e-3, "suspension.damping": 120e3},
        foreign_parameters={"track.supportCount": 60},
        interleaved=({}, {"wheel[1].flat.depth": 0.35e-3, "contact.position": 0.0}, {"speed": 25.0, "wheel[2].staticLoad": 70e3}),
        bad_inputs=[
            ("speed", float("nan")),
            ("speed", 151.0),
            ("wheel[1].staticLoad", -1.0),
            ("wheel[4].staticLoad", float("nan")),
            ("wheel[2].bogieDisplacement", float("nan")),
            ("wheel[3].bogieVelocity", float("-inf")),
            ("wheel[4].railIrregularity", 2.0),
        ],
        bad_parameters=[
            ("wheel.mass", -1.0),
            ("pad.stiffness", 0.0),
            ("wheel[2].offset", 0.0),
            ("wheel[4].offset", 500.0),
            ("track.supportCount", 20),
            ("track.elementsPerBay", 3),
        ],
    ),
}
