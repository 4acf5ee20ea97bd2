"""First-order-hold input extrapolation in a Jacobi master, measured (docs/cosimulation.md,
"What did not work: first-order hold").

    python examples/cosim/hold_extrapolation_study.py [--stop-time 3] [--steps 1e-3,2e-3,5e-3,1e-2]
        [--variants nothing,track-zv,...] [--fmu-dir DIR]

The half coach (WheelRail4.fmu under Vehicle.fmu, the interface Jacobian read from the track as
examples/cosim.py does) at 30 m/s on German high track (seed 1, no flat), stepped by a Jacobi
fmpy master that hands each FMU, through fmi2SetRealInputDerivatives, the first-order hold of
its inputs' own history, u(t) = u_n + (u_n − u_{n−1}) (t − t_n)/H: exactly what an FMU-side
extrapolation of its inputs would take through the input-ramp path, so the figures are those of
that option without building it. Each run is compared with the monolithic one (WheelRail4.fmu
with vehicle.model = 2, H = 0.1 ms) at its communication points: rms over the four contact
forces, % of Q. "unstable": an FMU refused an input that left its range.

Variants (the extrapolated inputs; the rest held):
- nothing: the Jacobian alone.
- track-zv: WheelRail4's bogieDisplacement and bogieVelocity.
- track-v-own-z: bogieVelocity, and bogieDisplacement at the rate of its own velocity input.
- track-v: bogieVelocity only.
- track-zv-at-set: track-zv, with the suspension force handed to Vehicle read at the bogie
  motion set (at its anchor), not at the ramps' end.
- vehicle-p: Vehicle's suspensionForce.
- vehicle-wheel-part: Vehicle's suspensionForce less the part Vehicle's own coupled motion
  explains (P_n − k_c z_b,n−1 − c_c v_b,n−1), extrapolated, the coupled part added back at its
  rate now (what Vehicle subtracts from a ramp).
- both: track-zv and vehicle-p (every continuous input: the layer-wide option).
- both-at-set: both, with the force at the bogie motion set.
"""

from __future__ import annotations

import argparse
import sys
import tempfile
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))
import cosim  # noqa: E402

Q = 61_128.5625  # the coach's static wheel load [N]
VARIANTS = ["nothing", "track-zv", "track-v-own-z", "track-v", "track-zv-at-set", "vehicle-p", "vehicle-wheel-part", "both",
            "both-at-set"]


def case(step: float, stop_time: float, fmu_dir: Path, host: str) -> argparse.Namespace:
    return cosim.parse(["--host", host, "--step", repr(step), "--stop-time", repr(stop_time), "--speed", "30", "--spectrum",
                        "germanHigh", "--seed", "1", "--output", "unused.csv", "--fmu-dir", str(fmu_dir)])


def run(variant: str, step: float, stop_time: float, fmu_dir: Path, work: Path) -> np.ndarray | None:
    """The contact forces at every communication point (time, four wheels), or None if unstable."""
    args = case(step, stop_time, fmu_dir, "fmpy")
    # A directory of its own: overwriting a loaded binary would crash the process.
    work = Path(tempfile.mkdtemp(prefix=f"{variant}-", dir=work))
    system = cosim.system_of(args)
    fmus = {name: fmu_dir / f"{name}.fmu" for name in (system.track, system.vehicle)}
    track, vehicle = cosim.Slave(fmus[system.track], system.track, work), cosim.Slave(fmus[system.vehicle], system.vehicle, work)
    to_track = [c for c in cosim.connections(system) if c.source_element == system.vehicle]
    to_vehicle = [c for c in cosim.connections(system) if c.source_element == system.track]
    motion_out, motion_in = vehicle.references([c.source for c in to_track]), track.references([c.target for c in to_track])
    force_out, force_in = track.references([c.source for c in to_vehicle]), vehicle.references([c.target for c in to_vehicle])
    names = [c.target for c in to_track]
    port = lambda name: name.rsplit(".", 1)[0]  # noqa: E731
    displacement = {port(n): k for k, n in enumerate(names) if n.endswith(".bogieDisplacement")}
    velocity = {port(n): k for k, n in enumerate(names) if n.endswith(".bogieVelocity")}
    ports = [port(c.target) for c in to_vehicle]
    track.set(cosim.settings(args, False))
    couplings = cosim.vehicle_settings(args, fmus, work)
    vehicle.set(couplings)
    k_c = [couplings[f"{p}.couplingStiffness"] for p in ports]
    c_c = [couplings[f"{p}.couplingDamping"] for p in ports]
    for slave in (track, vehicle):
        slave.fmu.setupExperiment(startTime=0.0, stopTime=stop_time)
        slave.fmu.enterInitializationMode()
    vehicle.fmu.exitInitializationMode()
    track.fmu.setReal(motion_in, vehicle.fmu.getReal(motion_out))
    track.fmu.exitInitializationMode()
    vehicle.fmu.setReal(force_in, track.fmu.getReal(force_out))
    contact = track.references(system.contact_forces)
    track_z, track_v = variant in ("track-zv", "track-zv-at-set", "both", "both-at-set"), variant != "nothing" and variant.startswith(("track", "both"))
    own_z = variant == "track-v-own-z"
    vehicle_p, wheel_part = variant in ("vehicle-p", "both", "both-at-set"), variant == "vehicle-wheel-part"
    at_set = variant.endswith("at-set")
    n = round(stop_time / step)
    out = np.zeros((n, 5))
    previous_motion = previous_force = previous_part = ramps = None
    try:
        for k in range(n):
            motion, force = vehicle.fmu.getReal(motion_out), track.fmu.getReal(force_out)
            if at_set and ramps is not None:
                # The track's force came from its ramps' end; hand Vehicle the force at the motion set.
                force = [f - (k_c[j] * ramps[displacement[p]] + c_c[j] * ramps[velocity[p]]) * step for j, (f, p) in enumerate(zip(force, ports))]
            track.fmu.setReal(motion_in, motion)
            vehicle.fmu.setReal(force_in, force)
            ramps = [0.0] * len(motion)
            if previous_motion is not None:
                for p in displacement:
                    if track_z:
                        ramps[displacement[p]] = (motion[displacement[p]] - previous_motion[displacement[p]]) / step
                    if track_v:
                        ramps[velocity[p]] = (motion[velocity[p]] - previous_motion[velocity[p]]) / step
            if own_z:
                for p in displacement:
                    ramps[displacement[p]] = motion[velocity[p]]
            if any(ramps):
                track.fmu.setRealInputDerivatives(motion_in, [1] * len(ramps), ramps)
            else:
                ramps = None
            if vehicle_p and previous_force is not None:
                vehicle.fmu.setRealInputDerivatives(force_in, [1] * len(force), [(a - b) / step for a, b in zip(force, previous_force)])
            if wheel_part:
                part = None
                if previous_motion is not None:
                    part = [f - k_c[j] * previous_motion[displacement[p]] - c_c[j] * previous_motion[velocity[p]]
                            for j, (f, p) in enumerate(zip(force, ports))]
                    if previous_part is not None:
                        acceleration = vehicle.fmu.getRealOutputDerivatives([motion_out[velocity[p]] for p in ports], [1] * len(ports))
                        rates = [(a - b) / step + k_c[j] * motion[velocity[p]] + c_c[j] * acceleration[j]
                                 for j, (a, b, p) in enumerate(zip(part, previous_part, ports))]
                        vehicle.fmu.setRealInputDerivatives(force_in, [1] * len(rates), rates)
                previous_part = part
            previous_motion, previous_force = motion, force
            track.fmu.doStep(currentCommunicationPoint=k * step, communicationStepSize=step)
            vehicle.fmu.doStep(currentCommunicationPoint=k * step, communicationStepSize=step)
            out[k, 0] = (k + 1) * step
            out[k, 1:] = track.fmu.getReal(contact)
    except Exception as e:  # fmpy's FMICallException: an input left its range
        if type(e).__name__ != "FMICallException":
            raise
        return None
    finally:
        for slave in (track, vehicle):
            slave.fmu.freeInstance()
    return out if np.all(np.isfinite(out)) else None


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--stop-time", type=float, default=3.0)
    parser.add_argument("--steps", default="1e-3,2e-3,5e-3,1e-2", help="communication steps H [s], comma separated")
    parser.add_argument("--variants", default=",".join(VARIANTS), help=f"comma separated, of {', '.join(VARIANTS)}")
    parser.add_argument("--fmu-dir", type=Path, default=cosim.default_fmu_dir())
    args = parser.parse_args(argv)
    steps = [float(h) for h in args.steps.split(",")]
    variants = args.variants.split(",")
    unknown = sorted(set(variants) - set(VARIANTS))
    if unknown:
        parser.error(f"unknown variants {unknown}")
    with tempfile.TemporaryDirectory(prefix="hold-extrapolation-") as temporary:
        work = Path(temporary)
        reference_args = case(1e-4, args.stop_time, args.fmu_dir, "monolithic")
        fmus = {"WheelRail4": args.fmu_dir / "WheelRail4.fmu"}
        reference = np.array(cosim.run_monolithic(reference_args, fmus, Path(tempfile.mkdtemp(prefix="monolithic-", dir=work))).rows)[:, :5]
        print("| extrapolated | " + " | ".join(f"{h * 1e3:g} ms" for h in steps) + " |")
        print("|---|" + "---|" * len(steps))
        for variant in variants:
            cells = []
            for h in steps:
                result = run(variant, h, args.stop_time, args.fmu_dir, work)
                if result is None:
                    cells.append("unstable")
                    continue
                difference = np.concatenate([result[:, 1 + w] - np.interp(result[:, 0], reference[:, 0], reference[:, 1 + w]) for w in range(4)])
                cells.append(f"{100 * np.sqrt(np.mean(difference ** 2)) / Q:.3g} %")
            print(f"| {variant} | " + " | ".join(cells) + " |", flush=True)
    return 0


if __name__ == "__main__":
    sys.exit(main())
