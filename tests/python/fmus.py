"""The FMUs under test, and what the generic tests need to know about each.

The list is the committed model descriptions (modelDescription/modelDescription.xml for
WheelRail, modelDescription/<modelIdentifier>.xml for every other FMU of src/fmus/mod.rs, which
tests/model_description.rs keeps equal to the registry). Test modules that set `EVERY_FMU = True`
run for every one of them (conftest.py parametrises the `fmu` fixture); the others are about
WheelRail.fmu alone.

FMUS gives each FMU its test data: the values the scenarios of fmu_scenarios.py and the importer
comparison use. An FMU without an entry fails test_every_fmu_has_test_data.

The track FMUs (an entry with `designs`) also keep their promises with a track design file's
values (tracks/*.toml, SPEC §8.1) as start values: DESIGNS gives what the tests need to know
about a design, and each track FMU's `designs` which design each test runs with (the
scenarios' cost is an instance's set-up, which a slab's second beam and the floating slab's 24
absorbing bays make larger: WheelRail.fmu's modal integrator decomposes the whole track).
"""

import os
import sys
from pathlib import Path

REPO = Path(__file__).resolve().parents[2]
COMMITTED = REPO / "modelDescription"
TARGET = Path(os.environ.get("CARGO_TARGET_DIR", REPO / "target"))
if not TARGET.is_absolute():
    TARGET = REPO / TARGET
# The directory of the built FMUs, `<modelIdentifier>.fmu` (WHEELRAIL_FMU_DIR names another).
FMU_DIR = Path(os.environ.get("WHEELRAIL_FMU_DIR", TARGET / "fmu"))
TRACKS = REPO / "tracks"
EXAMPLES = REPO / "examples"


def committed() -> list[str]:
    """modelIdentifiers of the committed model descriptions, WheelRail first."""
    ids = []
    for path in sorted(COMMITTED.glob("*.xml")):
        ids.append("WheelRail" if path.name == "modelDescription.xml" else path.stem)
    return sorted(ids, key=lambda i: (i != "WheelRail", i))


# The designs the track FMUs are tested with beyond the at-rest check (which runs every design),
# and what the tests need to know about each: `bad_parameters`, design values out of range or
# inconsistent with the rest of the design (tracks/README.md), each refused with fmi2Error and a
# logged reason naming the parameter (by fmi2Set* where the model description's range excludes
# it, else at fmi2ExitInitializationMode), the other values of the design applied.
DESIGNS = {
    "monoblock": dict(
        bad_parameters=[
            ("ballast.mass", -1.0),
            ("subgrade.stiffness", 0.0),  # with the design's ballast mass: the mass would float
            ("block.mass", 0.0),
            ("ballast.shearStiffness", float("nan")),
        ],
    ),
    "slab": dict(
        bad_parameters=[
            ("slab.length", 1.0),  # with track.support = 2: not a whole number of 0.6 m bays
            ("slab.massPerLength", 0.0),
            ("slab.bendingStiffness", -1.0),
        ],
    ),
    "floating-slab": dict(
        bad_parameters=[
            ("slab.length", 1.0),
            ("ballast.stiffness", 0.0),  # the slab's bearing
            ("track.absorbingBays", -1),
        ],
    ),
}


def design_path(name: str) -> Path:
    """tracks/NAME.toml."""
    return TRACKS / f"{name}.toml"


def design_start_values(name: str) -> dict:
    """The design tracks/NAME.toml as fmpy start values (examples/track_design.py)."""
    if str(EXAMPLES) not in sys.path:
        sys.path.insert(0, str(EXAMPLES))
    import track_design

    return track_design.start_values(design_path(name))


def all_designs() -> list[str]:
    """Every design file of tracks/, by name."""
    return sorted(path.stem for path in TRACKS.glob("*.toml"))


# In an FMU's `designs`: the test runs with every design of tracks/.
EVERY_DESIGN = "every design"


def designs_for(fmu: str, use: str) -> list[str]:
    """The designs the test `use` runs on `fmu` with (none for an FMU without a track)."""
    designs = FMUS[fmu].get("designs", {}).get(use, [])
    return all_designs() if designs == EVERY_DESIGN else list(designs)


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
        # Standing on a perfect track: the contact carries the static load and the ground all of
        # it (SPEC §8.2), the FMU's forces with the loads they carry and the ground force.
        at_rest=dict(settings={"speed": 0.0, "flat.depth": 0.0}, forces=[("contactForce", "staticLoad")], ground="groundForce"),
        # The designs each test runs with (tests/python/test_designs.py and the scenarios by name;
        # see DESIGNS). The floating slab's track (two beams over 16 + 2 × 24 bays, about 1030
        # DOFs, decomposed whole by the modal integrator) takes 10–15 s to set up on the 2-core
        # test machine, the slab's 3 s, the monoblock's 0.7 s: the floating slab runs at rest and
        # one state round trip, the slab the scenarios that make few instances.
        designs={
            "at_rest": EVERY_DESIGN,
            "model_description": EVERY_DESIGN,
            "get_set_state": ["monoblock", "floating-slab"],
            "serialize": ["monoblock", "slab"],
            "bad_inputs": ["monoblock"],
            "bad_parameters": ["monoblock", "slab"],
            "importers": ["monoblock"],
        },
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
        at_rest=dict(
            settings={"speed": 0.0, **{f"wheel[{i}].flat.depth": 0.0 for i in range(1, 5)}},
            forces=[(f"wheel[{i}].contactForce", f"wheel[{i}].staticLoad") for i in range(1, 5)],
            ground="groundForce",
        ),
        # The truncated integrator sets up every design in a second or less.
        designs={
            "at_rest": EVERY_DESIGN,
            "model_description": EVERY_DESIGN,
            **{scenario: ["monoblock", "slab", "floating-slab"] for scenario in ("get_set_state", "serialize", "bad_inputs", "bad_parameters")},
            "importers": ["floating-slab"],
        },
    ),
    "Vehicle": dict(
        # At rest under the start inputs (the static loads); the other runs push wheel 1.
        relative_outputs=[],
        reset_parameters={"vehicle.carBodyMass": 25e3, "vehicle.secondaryDamping": 20e3},
        foreign_parameters={"vehicle.bogieMass": 2000.0},
        interleaved=({}, {"vehicle.carBodyMass": 25e3}, {"wheel[1].suspensionForce": 55e3}),
        bad_inputs=[
            ("wheel[1].suspensionForce", float("nan")),
            ("wheel[2].suspensionForce", float("inf")),
            ("wheel[4].suspensionForce", 2e8),
        ],
        bad_parameters=[
            ("vehicle.carBodyMass", -1.0),
            ("vehicle.carBodyMass", float("nan")),
            ("vehicle.wheelbase", 30.0),
            ("solver.timeStep", 0.0),
            ("wheel.mass", 0.0),
        ],
    ),
    "Coach": dict(
        # At rest under the start inputs (the static loads); the other runs push one side.
        relative_outputs=[],
        reset_parameters={"vehicle.carBodyMass": 40e3, "vehicle.secondaryDamping": 20e3},
        foreign_parameters={"vehicle.bogieMass": 2500.0},
        interleaved=({}, {"vehicle.carBodyMass": 40e3}, {"wheelset[1].left.suspensionForce": 55e3}),
        bad_inputs=[
            ("wheelset[1].left.suspensionForce", float("nan")),
            ("wheelset[2].right.suspensionForce", float("inf")),
            ("wheelset[4].right.suspensionForce", 2e8),
        ],
        bad_parameters=[
            ("vehicle.carBodyRollInertia", -1.0),
            ("vehicle.carBodyMass", float("nan")),
            ("vehicle.wheelbase", 30.0),
            ("solver.timeStep", 0.0),
            ("wheelset.mass", 0.0),
            ("suspension.lateralSemiSpacing", 0.0),
        ],
    ),
    "WheelsetTrack": dict(
        relative_outputs=["wheelset[1].left.contactForce"],
        # Wheelset 1's left wheel carries the paper's flat; its right wheel is round.
        peak=("wheelset[1].left.contactForce", 140e3, 155e3),
        distance=("distance", "speed"),
        reset_parameters={"wheelset[1].left.flat.depth": 0.3e-3, "suspension.damping": 120e3},
        foreign_parameters={"track.supportCount": 60},
        interleaved=(
            {},
            {"wheelset[1].left.flat.depth": 0.35e-3, "contact.position": 0.0},
            {"speed": 25.0, "wheelset[2].right.staticLoad": 70e3},
        ),
        bad_inputs=[
            ("speed", float("nan")),
            ("speed", 151.0),
            ("wheelset[1].left.staticLoad", -1.0),
            ("wheelset[4].right.staticLoad", float("nan")),
            ("wheelset[2].left.bogieDisplacement", float("nan")),
            ("wheelset[3].right.bogieVelocity", float("-inf")),
            ("wheelset[4].left.railIrregularity", 2.0),
        ],
        bad_parameters=[
            ("wheelset.mass", -1.0),
            ("pad.stiffness", 0.0),
            ("wheelset[2].offset", 0.0),
            ("wheelset[4].offset", 500.0),
            ("track.supportCount", 20),
            ("track.elementsPerBay", 3),
            ("sleeper.rollInertia", 0.0),
        ],
        at_rest=dict(
            settings={"speed": 0.0, **{f"wheelset[{i}].{side}.flat.depth": 0.0 for i in range(1, 5) for side in ("left", "right")}},
            forces=[(f"wheelset[{i}].{side}.contactForce", f"wheelset[{i}].{side}.staticLoad") for i in range(1, 5) for side in ("left", "right")],
            ground="groundForce",
        ),
        designs={
            "at_rest": EVERY_DESIGN,
            "model_description": EVERY_DESIGN,
            **{scenario: ["monoblock", "floating-slab"] for scenario in ("get_set_state", "serialize", "bad_inputs", "bad_parameters")},
            "importers": ["monoblock"],
        },
    ),
}
