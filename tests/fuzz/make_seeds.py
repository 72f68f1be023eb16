#!/usr/bin/env python3
"""Write the binary seed inputs of fuzz_guidance_tick and fuzz_field_planner.

Usage: python3 tests/fuzz/make_seeds.py [CORPUS_ROOT]   (default: tests/fuzz/corpus)

The encoding is FuzzInput's (tests/fuzz/fuzz_input.hpp): every scalar is a selector byte
(0 = default, 128 + int16 = n/16, 192 + index = special value, 224 + raw IEEE bytes) and
past the end every read is a default. The field lists below follow the decoders in
fuzz_guidance_tick.cpp and fuzz_field_planner.cpp one to one; change them together.
Only the standard library is used.
"""
import struct
import sys
from pathlib import Path

# --- FuzzInput encoding ---------------------------------------------------------------------
DEFAULT = b"\x00"
SPECIAL = {"nan": 0, "inf": 1, "-inf": 2, "0": 3, "-0": 4, "max": 5, "lowest": 6,
           "denorm": 7, "min": 8, "1e30": 9, "-1e30": 10, "eps": 11}


def num(x):
    """A plain number, rounded to 1/16."""
    return bytes([128]) + struct.pack("<h", int(round(x * 16)))


def special(name):
    return bytes([192, SPECIAL[name]])


def raw(x, scalar):
    return bytes([224]) + (struct.pack("<f", x) if scalar == "float" else struct.pack("<d", x))


def enum(byte):
    """An enum byte: 0 keeps the default, 1..127 map modulo the value count (so for a
    3-value enum 1, 2, 3 give values 1, 2, 0), 128..255 pass through (out of range)."""
    return bytes([byte])


def count(n):
    return bytes([64]) + struct.pack("<H", n)


# --- fuzz_guidance_tick ---------------------------------------------------------------------
PARAM_FIELDS = (
    "lookahead_h_m lookahead_v_m vertical_mode "
    "h.law h.integral_gain h.adaptive_gain h.crab_bound_rad "
    "v.law v.integral_gain v.adaptive_gain v.crab_bound_rad "
    "max_pitch_rad switch_rule switch_radius_m default_speed_mps "
    "div.max_track_error_m div.track_error_time_s div.min_progress_mps div.progress_time_s "
    "heading_law smc.K smc.T smc.lambda smc.Kd smc.Ksigma smc.phi smc.shape smc.rudder_limit "
    "smc.ref.omega smc.ref.zeta smc.ref.rate smc.ref.accel "
    "lqr.K lqr.T lqr.h lqr.q_heading lqr.q_rate lqr.q_integral lqr.r lqr.rudder_limit "
    "lqr.max_iterations lqr.tolerance lqr.ref.omega lqr.ref.zeta lqr.ref.rate lqr.ref.accel "
    "vertical depth.look_ahead depth.max_pitch depth.ki "
    "pitch.K pitch.T pitch.restoring pitch.lambda pitch.Kd pitch.Ksigma pitch.phi pitch.shape "
    "pitch.limit pitch.ref.omega pitch.ref.zeta pitch.ref.rate pitch.ref.accel "
    "speed.a speed.b speed.kp speed.ki speed.rpm_limit "
    "turn_radius_m nav.max_speed nav.jump_margin nav.still_tolerance nav.min_moving_speed "
    "nav.stale_time nav.confirm_samples line.approach_angle line.gain line.v.lookahead "
    "line.v.max_pitch orbit.gain orbit.v.lookahead orbit.v.max_pitch"
).split()


def params(**fields):
    """One parameter set: every field default unless given (as encoded bytes)."""
    unknown = set(fields) - set(PARAM_FIELDS)
    assert not unknown, unknown
    return b"".join(fields.get(name, DEFAULT) for name in PARAM_FIELDS)


def path(points=None, min_segment=None):
    """A path: None = the decoder's default 4-point lawnmower. points: (x, y, z[, speed])."""
    out = bytes([1]) + num(min_segment) if min_segment is not None else bytes([0])
    if points is None:
        return out + DEFAULT + b"\x00" * (4 * 4)
    out += count(len(points))
    for p in points:
        out += b"".join(c if isinstance(c, bytes) else num(c) for c in p[:3])
        out += (bytes([1]) + num(p[3])) if len(p) > 3 else bytes([0])
    return out


def fly(n):
    """n ticks of the reduced vehicle at the default dt."""
    out = b""
    while n > 0:
        out += bytes([3, min(n, 255)])
        n -= 255
    return out


def tick(dt=DEFAULT, nav=None):
    """One tick, nav = list of 10 encoded values (x y z roll pitch heading surge sway q r) or None."""
    if nav is None:
        return bytes([0, 0]) + dt
    nav = list(nav) + [DEFAULT] * (10 - len(nav))
    return bytes([0, 1]) + b"".join(nav) + dt


def line(origin=(DEFAULT,) * 3, course=DEFAULT, length=DEFAULT, replan=DEFAULT):
    """Op 8: setLine(origin, course, length, replan), each an encoded value."""
    return bytes([8]) + b"".join(origin) + course + length + replan


def orbit(centre=(DEFAULT,) * 3, radius=DEFAULT, direction=b"\x00", length=DEFAULT, replan=DEFAULT):
    """Op 9: setOrbit(centre, radius, direction byte, length, replan)."""
    return bytes([9]) + b"".join(centre) + radius + direction + length + replan


def guidance_seeds():
    f, d = b"\x00", b"\x01"
    bad_params = [
        params(lookahead_h_m=special("nan")),
        params(**{"speed.rpm_limit": num(-10)}),
        params(switch_rule=enum(200)),
        params(heading_law=enum(1), **{"lqr.r": num(0)}),
        params(switch_rule=enum(2), switch_radius_m=num(100)),
        params(**{"smc.ref.rate": special("inf")}),
    ]
    return {
        "float_defaults_fly": f + params() + path() + fly(1100),
        "double_defaults_fly": d + params() + path() + fly(1100),
        "double_lqr_depth_ilos": d + params(heading_law=enum(1), vertical=enum(1),
                                            **{"h.law": enum(1), "h.integral_gain": num(0.5),
                                               "v.law": enum(1), "v.integral_gain": num(0.5)})
        + path() + fly(1100),
        "float_alos_sphere": f + params(switch_rule=enum(2), switch_radius_m=num(4),
                                        **{"h.law": enum(2), "h.adaptive_gain": num(0.02),
                                           "v.law": enum(2), "v.adaptive_gain": num(0.02)})
        + path() + fly(1100),
        "double_tanh_decoupled_speeds": d + params(vertical_mode=enum(1), switch_rule=enum(1),
                                                   **{"smc.shape": enum(1), "pitch.shape": enum(1)})
        + path([(0, 0, 5, 1.0), (40, 0, 8, 2.0), (40, 40, 8), (0, 40, 20, 0.5)]) + fly(1100),
        "double_bad_nav_and_dt": d + params() + path() + fly(20)
        + tick(nav=[special("nan")]) + tick(dt=num(0)) + tick(dt=num(-1)) + tick(dt=special("inf"))
        + tick(nav=[DEFAULT] * 9 + [special("-inf")]) + tick(dt=special("denorm")) + fly(20),
        "float_bad_params_midflight": f + params() + path() + fly(30)
        + b"".join(bytes([4]) + p + fly(10) for p in bad_params),
        "double_bad_paths_midflight": d + params() + path() + fly(30)
        + bytes([5]) + path([(0, 0, 0)]) + fly(5)
        + bytes([5]) + path([(0, 0, 0), (0, 0, 0.001)]) + fly(5)
        + bytes([5]) + path([(i * 10, 0, 0) for i in range(10)]) + fly(5)
        + bytes([5]) + path([(0, 0, 0), (special("nan"), 0, 0), (10, 0, 0)]) + fly(5),
        "float_extremes": f + params(lookahead_h_m=special("1e30"), default_speed_mps=special("max"))
        + path([(special("-1e30"), 0, 0), (special("1e30"), 0, 0)])
        + tick(nav=[special("max"), special("lowest")]) + tick(dt=special("1e30")) + fly(10),
        "float_wheel_over_turns": f + params(switch_rule=enum(3), turn_radius_m=num(15))
        + path([(0, 0, 5), (60, 0, 5), (60, 60, 8), (0, 60, 8), (0, 120, 5)]) + fly(1500),
        "double_wheel_over_bad_radius": d + params() + path() + fly(20)
        + bytes([4]) + params(switch_rule=enum(3), turn_radius_m=num(0)) + fly(5)
        + bytes([4]) + params(switch_rule=enum(3), turn_radius_m=special("nan")) + fly(5)
        + bytes([4]) + params(switch_rule=enum(3), turn_radius_m=special("inf")) + fly(300),
        "double_line_then_orbit": d + params() + path() + fly(30)
        + line(course=num(1.0), length=num(150)) + fly(400)
        + orbit(radius=num(25), direction=b"\x02", replan=enum(1)) + fly(600)
        + line(length=special("nan")) + orbit(radius=num(-1)) + orbit(direction=b"\xc8")
        + bytes([5]) + path() + fly(50),
        "float_fields_hostile": f + params(**{"line.gain": num(40), "orbit.gain": special("1e30"),
                                              "line.v.max_pitch": num(1.5)})
        + path() + line(origin=(special("1e30"), DEFAULT, DEFAULT)) + fly(20)
        + orbit(centre=(special("max"), DEFAULT, DEFAULT), radius=special("denorm")) + fly(20)
        + tick(nav=[DEFAULT] * 7 + [special("nan")]) + fly(20),
        "double_nav_monitor_params": d + params(**{"nav.max_speed": num(0.5), "nav.stale_time": num(0.2),
                                                   "nav.confirm_samples": bytes([64, 2, 0])})
        + path() + fly(40) + tick(nav=[num(500)]) + fly(30)
        + bytes([4]) + params(**{"nav.confirm_samples": bytes([64, 0, 0])}) + fly(5),
        "double_reset_and_reparam": d + params() + path() + fly(300) + bytes([6]) + fly(50)
        + bytes([4]) + params(lookahead_h_m=num(3), max_pitch_rad=num(0.1)) + fly(100)
        + bytes([7]) + num(0.05) + fly(10),
    }


# --- fuzz_field_planner ---------------------------------------------------------------------
def planner_input(scalar="double", gains=(), goal_first=False, goal=None, obstacles=None,
                  start=None, planner=(), probes=()):
    """gains: 4 encoded values; goal/start: 3 encoded values; obstacles: list of 4-tuples
    (x, y, z, r) or None for the decoder's two defaults; planner: 9 encoded values."""
    out = bytes([0 if scalar == "float" else 1])
    out += b"".join(list(gains) + [DEFAULT] * (4 - len(gains)))
    out += bytes([1 if goal_first else 0])
    goal_bytes = b"".join(num(c) for c in goal) if goal else DEFAULT * 3
    if goal_first:
        out += goal_bytes
    if obstacles is None:
        out += DEFAULT + DEFAULT * 8
    else:
        out += count(len(obstacles))
        for o in obstacles:
            out += b"".join(num(c) for c in o)
    if not goal_first:
        out += goal_bytes
    out += b"".join(num(c) for c in start) if start else DEFAULT * 3
    out += b"".join(list(planner) + [DEFAULT] * (9 - len(planner)))
    for p in probes:
        out += b"".join(p)
    return out


def planner_seeds():
    return {
        "double_defaults": planner_input(),
        "float_defaults": planner_input("float"),
        "double_local_minimum": planner_input(obstacles=[(50, 0, 10, 10)], goal=(100, 0, 10)),
        "float_goal_inside_obstacle": planner_input("float", goal_first=True, goal=(50, 0, 10),
                                                    obstacles=[(50, 0, 10, 5), (60, 0, 10, 3)]),
        "double_start_inside_obstacle": planner_input(obstacles=[(0, 0, 10, 3)]),
        "double_capacity": planner_input(obstacles=[(20 + 8 * i, (-1) ** i * 6, 10, 2) for i in range(10)]),
        "float_bad_params": planner_input("float", gains=[special("nan")], planner=[num(-1)]),
        "double_probes": planner_input(probes=[(special("max"), DEFAULT, DEFAULT),
                                              (num(30), num(3), num(10)),
                                              (special("nan"), DEFAULT, DEFAULT)]),
    }


def main():
    root = Path(sys.argv[1]) if len(sys.argv) > 1 else Path(__file__).resolve().parent / "corpus"
    for target, seeds in (("fuzz_guidance_tick", guidance_seeds()),
                          ("fuzz_field_planner", planner_seeds())):
        folder = root / target
        folder.mkdir(parents=True, exist_ok=True)
        for name, data in seeds.items():
            (folder / f"seed_{name}.bin").write_bytes(data)
        print(f"{folder}: {len(seeds)} seeds")


if __name__ == "__main__":
    main()
