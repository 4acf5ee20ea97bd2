"""The FMU as a user drives it with fmpy.simulate_fmu: against the CLI, the paper case, and
input signals given as numpy structured arrays.

fmpy's input semantics (fmpy 0.3.32, simulation.Input and simulateCS), which the assertions
below follow: before each doStep(t, H) the host sets every continuous input to its value at the
communication point t, linearly interpolated in the signal table (held before the first and
after the last sample); a repeated time in the table is a step, and at that instant the value
after the step is used. The FMU holds inputs constant over a communication step. So the speed
the model sees over [t_k, t_k + H] is v(t_k), and the rolled distance is the left Riemann sum
of the speed signal.
"""

import numpy as np
from fmpy import simulate_fmu

STOP = 0.02
INTERVAL = 1e-4
PAPER_PEAK = 147.4e3  # SPEC §4: paper case at the default dt = 0.1 ms [N]


def output_names(model_description):
    return [v.name for v in model_description.modelVariables if v.causality == "output"]


def start(model_description, name):
    return float(next(v for v in model_description.modelVariables if v.name == name).start)


def simulate(fmu_path, model_description, stop_time=STOP, **kwargs):
    return simulate_fmu(
        fmu_path,
        stop_time=stop_time,
        output_interval=INTERVAL,
        output=output_names(model_description),
        **kwargs,
    )


def assert_same_as_cli(result, table, names, rtol=1e-12, exact=False):
    assert len(result) == len(table), f"{len(result)} fmpy rows vs {len(table)} CLI rows"
    np.testing.assert_allclose(result["time"], table["time"], rtol=0, atol=1e-15)
    identical = 0
    for name in names:
        fmu = np.asarray(result[name], dtype=np.float64)
        cli = np.asarray(table[name], dtype=np.float64)
        scale = max(float(np.max(np.abs(cli))), np.finfo(float).tiny)
        worst = float(np.max(np.abs(fmu - cli)))
        k = int(np.argmax(np.abs(fmu - cli)))
        assert worst <= rtol * scale, f"{name}: largest difference {worst:.3e} at t = {table['time'][k]} ({fmu[k]!r} vs {cli[k]!r})"
        identical += int(np.array_equal(fmu, cli))
        assert not exact or np.array_equal(fmu, cli), f"{name}: not bit-identical to the CLI (largest difference {worst:.3e})"
    print(f"{identical} of {len(names)} outputs bit-identical to the CLI, the rest within {rtol:g} of their scale")


def test_paper_case_equals_the_cli(fmu_path, model_description, run_cli):
    result = simulate(fmu_path, model_description)
    table = run_cli(stop_time=STOP, output_interval=INTERVAL)
    assert list(table.dtype.names) == ["time"] + output_names(model_description)
    # fmpy's steps t_(k+1) - t_k differ from H by round-off; the model takes each as one step of
    # exactly dt (Simulation::substeps), so the numbers are the CLI's bit for bit.
    assert_same_as_cli(result, table, output_names(model_description), exact=True)


def test_other_settings_equal_the_cli(fmu_path, model_description, run_cli):
    settings = {
        "flat.depth": 0.35e-3,
        "flat.length": 30e-3,
        "track.supportCount": 24,
        "contact.position": 0.25,
        "pad.stiffness": 200e6,
        "speed": 25.0,
        "staticLoad": 70e3,
    }
    result = simulate(fmu_path, model_description, start_values=settings)
    table = run_cli(settings, stop_time=STOP, output_interval=INTERVAL)
    assert_same_as_cli(result, table, output_names(model_description))
    # And the settings did change the run.
    assert abs(table["contactForce"][0] - 70e3) < 1e-6


def test_paper_case_physics(fmu_path, model_description):
    result = simulate(fmu_path, model_description)
    force = result["contactForce"]
    q = start(model_description, "staticLoad")
    assert abs(force[0] - q) <= 1e-9 * q, "static start: F = Q"
    peak = float(np.max(force))
    assert abs(peak - PAPER_PEAK) <= 0.01 * PAPER_PEAK, f"peak {peak / 1e3:.2f} kN, SPEC §4: 147.4 kN"
    assert float(np.min(force)) < 5e3, "the contact is nearly lost after the flat (SPEC §4: about 2.6 kN)"
    # The flat reaches the contact at s0 / v = 0.1 m / 18 m/s: nothing happens before.
    before = result["time"] < 0.1 / 18.0 - 1e-9
    assert np.all(np.abs(force[before] - q) <= 1e-6 * q)
    assert np.all(result["irregularity"] >= 0.0) and float(np.max(result["irregularity"])) <= 0.2e-3 * (1 + 1e-12)


def test_speed_ramp_distance_is_the_held_speed_integrated(fmu_path, model_description):
    t_signal = np.array([0.0, STOP])
    v_signal = np.array([10.0, 30.0])
    signals = np.array(list(zip(t_signal, v_signal)), dtype=[("time", np.float64), ("speed", np.float64)])
    result = simulate(fmu_path, model_description, input=signals)
    t = result["time"]
    # fmpy's interpolation, evaluated at each communication point t_k (w0 v0 + (1 - w0) v1).
    w0 = (t_signal[1] - t[:-1]) / (t_signal[1] - t_signal[0])
    held = w0 * v_signal[0] + (1 - w0) * v_signal[1]
    expected = np.concatenate([[0.0], np.cumsum(held * np.diff(t))])
    distance = result["distance"]
    np.testing.assert_allclose(distance, expected, rtol=1e-12, atol=1e-15)
    # Holding the speed over each step loses half a step's acceleration against the exact
    # integral of the ramp: 0.5 a H t.
    exact = 10.0 * t + 0.5 * 1000.0 * t**2
    np.testing.assert_allclose(exact - distance, 0.5 * 1000.0 * INTERVAL * t, rtol=1e-6, atol=1e-15)


def test_static_load_step_settles_on_the_new_load(fmu_path, model_description):
    q0 = start(model_description, "staticLoad")
    q1 = 80e3
    signals = np.array(
        [(0.0, q0), (0.02, q0), (0.02, q1), (0.1, q1)],
        dtype=[("time", np.float64), ("staticLoad", np.float64)],
    )
    result = simulate(fmu_path, model_description, stop_time=0.1, input=signals, start_values={"flat.depth": 0.0})
    t, force = result["time"], result["contactForce"]
    before = t < 0.02 - 1e-9
    np.testing.assert_allclose(force[before], q0, rtol=1e-9)
    settled = t >= 0.07
    mean = float(np.mean(force[settled]))
    assert abs(mean - q1) <= 0.01 * q1, f"mean contact force {mean:.1f} N after the step to {q1} N"
    assert abs(force[-1] - q1) <= 0.01 * q1
    assert not np.any(result["contactLost"])


def test_bogie_motion_loads_the_wheel_through_the_suspension(fmu_path, model_description):
    dz = 1e-3  # bogie moves 1 mm down over 0.1 s (10 mm/s), then holds
    signals = np.array(
        [
            (0.0, 0.0, 0.0),
            (0.01, 0.0, 0.0),
            (0.01, 0.0, dz / 0.1),
            (0.11, dz, dz / 0.1),
            (0.11, dz, 0.0),
            (0.3, dz, 0.0),
        ],
        dtype=[("time", np.float64), ("bogieDisplacement", np.float64), ("bogieVelocity", np.float64)],
    )
    result = simulate(fmu_path, model_description, stop_time=0.3, input=signals, start_values={"flat.depth": 0.0})
    t, force, wheel = result["time"], result["contactForce"], result["wheelDisplacement"]
    q = start(model_description, "staticLoad")
    k_r = start(model_description, "suspension.stiffness")
    c_r = start(model_description, "suspension.damping")
    # Compliance under the wheel at the static point: track (rail deflection per load) plus
    # the linearised Hertz spring, d(delta)/dF = 2 delta / (3 F).
    compliance = result["railDisplacement"][0] / q + 2.0 * result["contactDeflection"][0] / (3.0 * q)
    share = 1.0 / (1.0 + k_r * compliance)
    # Held at the end: the suspension spring passes k_r dz, less the part the wheel gives way.
    expected = k_r * dz * share
    held = t >= 0.25
    delta_force = float(np.mean(force[held])) - q
    assert delta_force > 0, "pushing the bogie down presses the wheel on the rail"
    assert abs(delta_force - expected) <= 0.03 * expected, f"force change {delta_force:.1f} N, expected about {expected:.1f} N"
    delta_wheel = float(np.mean(wheel[held])) - wheel[0]
    assert delta_wheel > 0, "the wheel follows the bogie down"
    assert abs(delta_wheel - compliance * delta_force) <= 0.03 * compliance * delta_force
    # Mid-ramp the damper adds c_r dz/dt: the quasi-static force at t = 0.1 s.
    k = int(np.argmin(np.abs(t - 0.1)))
    ramp = (k_r * dz * (t[k] - 0.01) / 0.1 + c_r * dz / 0.1) * share
    assert abs((force[k] - q) - ramp) <= 0.05 * ramp, f"force change {force[k] - q:.1f} N at t = 0.1 s, expected about {ramp:.1f} N"
