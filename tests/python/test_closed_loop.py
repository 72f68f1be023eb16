"""The core object flies three_wp to completion around a plant stepped from Python, and the
Python loop is auvsim's loop: the same states, tick for tick."""
import math

import numpy as np
import pytest

import auvlos


def fly(scenario, follower, plant, every=1, current=None):
    dt, k, rows = scenario.dt_s, 0, []
    while True:
        nav = auvlos.NavState.from_plant(plant.eta, plant.nu)
        out = follower.update(nav, dt)
        if k % every == 0 or out.guidance.finished:
            rows.append(np.concatenate(([k * dt], plant.eta, [out.command.rudder_rad, out.guidance.cross_track_m])))
        if out.guidance.finished or k * dt >= scenario.t_max_s:
            return out, np.array(rows)
        c = out.command
        plant.step(c.rudder_rad, c.stern_plane_rad, c.rpm, dt, *(current.sample(dt) if current else (0.0, 0.0)))
        k += 1


@pytest.fixture(scope="module")
def three_wp(three_wp_path):
    return auvlos.load_scenario(three_wp_path)


def test_the_python_loop_flies_three_wp_to_completion(three_wp):
    out, rows = fly(three_wp, auvlos.Mission(three_wp), auvlos.Plant(three_wp))
    assert out.status == "finished" and out.guidance.finished
    assert out.guidance.segment == 2
    end = three_wp.waypoints_ned_m[-1]
    assert np.linalg.norm(rows[-1, 1:4] - end) < 1.0
    assert rows[-1, 0] < three_wp.t_max_s
    assert np.max(np.abs(rows[rows[:, 0] > 60, 8])) < 15.0  # cross-track after the first turn [m]


@pytest.mark.parametrize("name", ["three_wp", "cross_current_alos", "orbit_field"])
def test_the_python_loop_is_auvsims_loop_bit_for_bit(name, source_dir):
    s = auvlos.load_scenario(source_dir / "scenarios" / f"{name}.yaml")
    log = auvlos.run(s).log
    every = round(1.0 / (s.log_rate_hz * s.dt_s))
    _, rows = fly(s, auvlos.Mission(s), auvlos.Plant(s), every, auvlos.Current(s))
    assert len(rows) == len(log["t_s"])
    for c, name in enumerate(["t_s", "x_m", "y_m", "z_m", "phi_rad", "theta_rad", "psi_rad", "delta_r_cmd_rad", "y_e_m"]):
        assert np.array_equal(rows[:, c], log[name]), name


def test_the_current_is_the_scenarios(source_dir):
    s = auvlos.load_scenario(source_dir / "scenarios" / "cross_current_alos.yaml")
    assert auvlos.Current(s).now == pytest.approx((0.4, math.pi / 2))
    varied = auvlos.scenario_from_dict({"waypoints": [[0, 0, 5], [100, 0, 5]],
                                        "current": {"speed_mps": 0.3, "variation": {"speed_stddev_mps": 0.1}}})
    a, b = auvlos.Current(varied), auvlos.Current(varied)
    draws = [a.sample(1.0) for _ in range(50)]
    assert draws == [b.sample(1.0) for _ in range(50)]  # seeded
    assert len({d[0] for d in draws}) == 50 and all(d[0] >= 0 for d in draws)


def test_one_stage_replaced_in_python(three_wp):
    """auvlos guidance and autopilot, with a Python heading law (a proportional rudder on the
    heading error) in the yaw loop: still reaches every waypoint."""
    guidance, autopilot, plant = auvlos.LosGuidance(three_wp), auvlos.Autopilot(three_wp), auvlos.Plant(three_wp)
    dt = three_wp.dt_s
    for k in range(int(three_wp.t_max_s / dt)):
        nav = auvlos.NavState.from_plant(plant.eta, plant.nu)
        g = guidance.update(nav.pos_ned, dt)
        if g.finished:
            break
        ref = auvlos.AttitudeReference(heading_rad=g.heading_rad, pitch_rad=g.pitch_rad, speed_mps=g.speed_mps)
        c = autopilot.update(ref, nav, dt)
        error = math.remainder(g.heading_rad - nav.heading_rad, 2 * math.pi)
        rudder = max(-0.3, min(0.3, 1.5 * error - 2.0 * nav.yaw_rate_radps))
        plant.step(rudder, c.stern_plane_rad, c.rpm, dt)
    assert g.finished and g.segment == 2


def test_bad_input_raises_with_the_status_name(three_wp):
    f = auvlos.Mission(three_wp)
    good = f.update(auvlos.NavState(pos_ned=[0, 0, 5], surge_mps=1.3), 0.02)
    assert good.status == "ok"
    nan = auvlos.NavState(pos_ned=[float("nan"), 0, 5])
    with pytest.raises(auvlos.StatusError) as info:
        f.update(nan, 0.02)
    assert info.value.status == "non_finite_input"
    assert "Mission.update: non_finite_input" in str(info.value)
    held = f.update(nan, 0.02, strict=False)  # the core's own behaviour: output held, status says why
    assert held.status == "non_finite_input"
    assert held.command.rudder_rad == good.command.rudder_rad and math.isfinite(held.command.rpm)
    with pytest.raises(auvlos.StatusError, match="invalid_parameter"):
        f.update(auvlos.NavState(pos_ned=[0, 0, 5]), 0.0)
    with pytest.raises(auvlos.StatusError) as info:
        f.set_path([[0, 0, 0], [0, 0, 0]])
    assert info.value.status in auvlos.STATUS_NAMES


def test_plant_refusals_raise(three_wp):
    plant = auvlos.Plant(three_wp)
    before = plant.eta.copy()
    with pytest.raises(auvlos.StatusError) as info:
        plant.step(0.0, 0.0, float("nan"), 0.02)
    assert info.value.status == "non_finite_input"
    assert np.array_equal(plant.eta, before)
    with pytest.raises(auvlos.StatusError, match="pitch_singular"):
        plant.set_state([0, 0, 5, 0, math.radians(89), 0], [0] * 6)


def test_the_mission_knows_its_source_and_replans(source_dir, three_wp):
    orbit = auvlos.Mission(auvlos.load_scenario(source_dir / "scenarios" / "orbit_field.yaml"))
    assert orbit.source == "orbit_field"
    m = auvlos.Mission(three_wp)
    assert m.source == "waypoints"
    m.set_line([0, 0, 5], 0.0, 100.0)
    out = m.update(auvlos.NavState(pos_ned=[0, 3, 5], surge_mps=1.3), 0.02)
    assert out.source == "line_field" and out.navigation.action == "use"
    with pytest.raises(auvlos.StatusError, match="invalid_parameter"):
        m.set_orbit([0, 0, 5], -1.0, True, 100.0)
