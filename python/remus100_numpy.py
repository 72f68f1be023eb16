#!/usr/bin/env python3
"""A NumPy REMUS 100 plant step, written for auvlos as the Python side of the closed-loop
speed comparison in docs/benchmarks.md (auvbench's `ClosedLoopRk4Step` against a Python step).

The model is the one of src/plant/remus100.cpp (T. I. Fossen, Handbook of Marine Craft
Hydrodynamics and Motion Control, 2nd ed., 2021; the REMUS 100 model of his Python Vehicle
Simulator; propeller data of Allen, Vorus & Prestero 2000), written the way a NumPy simulator
usually is: the 6x6 inertia, Coriolis and damping matrices built per call, the cross-flow
strips summed in a Python loop, one forward-Euler step per tick (ν first, then η with the new
ν). It is checked against the 100 published reference rows before it is timed (ν̇ to 1e-9).

Usage (from the source tree):
  /usr/bin/python3 python/remus100_numpy.py [tests/sim/plant/data/remus100-dynamics-sample.csv]
prints the largest deviation from the reference rows and the CPU time of one Euler step
(best of 5 runs of 20,000 steps; a fixed command, no controller: a lower bound of a Python
closed loop's step).
"""
import csv
import math
import sys
import time

import numpy as np

RHO, G = 1026.0, 9.81
L, D = 1.6, 0.19
R_G, R_B = np.array([0.0, 0.0, 0.02]), np.zeros(3)
CD_HULL, CD_CROSS = 0.42, 1.1977288343558283
T_SURGE = T_SWAY = T_HEAVE = 20.0
ZETA_ROLL, ZETA_PITCH, T_YAW = 0.3, 0.8, 1.0
A_FIN, CL_RUDDER, CL_STERN = 0.00665, 0.5, 0.7
DELTA_MAX, N_MAX, T_FIN, T_PROP = math.radians(15.0), 1525.0, 0.1, 1.0
D_PROP, T_DEDUCT, VA_RATIO, J_MAX = 0.14, 0.1, 0.944, 0.6632
KT0, KQ0, KT_MAX, KQ_MAX = 0.4566, 0.0700, 0.1798, 0.0312


def skew(a):
    return np.array([[0.0, -a[2], a[1]], [a[2], 0.0, -a[0]], [-a[1], a[0], 0.0]])


def coriolis(m, nu):
    """C(ν) of a symmetric 6x6 inertia matrix (Fossen 2021, ch. 3)."""
    a1 = m[0:3, 0:3] @ nu[0:3] + m[0:3, 3:6] @ nu[3:6]
    a2 = m[3:6, 0:3] @ nu[0:3] + m[3:6, 3:6] @ nu[3:6]
    c = np.zeros((6, 6))
    c[0:3, 3:6] = -skew(a1)
    c[3:6, 0:3] = -skew(a1)
    c[3:6, 3:6] = -skew(a2)
    return c


class Remus100:
    def __init__(self):
        a, b = L / 2, D / 2
        m = 4 / 3 * math.pi * RHO * a * b * b
        ix, iy = 2 / 5 * m * b * b, 1 / 5 * m * (a * a + b * b)
        h = np.eye(6)
        h[0:3, 3:6] = skew(R_G).T
        self.m_rb = h.T @ np.diag([m, m, m, ix, iy, iy]) @ h
        e = math.sqrt(1 - (b / a) ** 2)
        log_term = math.log((1 + e) / (1 - e))
        alpha0 = 2 * (1 - e * e) / e ** 3 * (0.5 * log_term - e)
        beta0 = 1 / e ** 2 - (1 - e * e) / (2 * e ** 3) * log_term
        k1, k2 = alpha0 / (2 - alpha0), beta0 / (2 - beta0)
        kp = e ** 4 * (beta0 - alpha0) / ((2 - e * e) * (2 * e * e - (2 - e * e) * (beta0 - alpha0)))
        self.m_a = np.diag([m * k1, m * k2, m * k2, 0.3 * ix, kp * iy, kp * iy])
        self.m_inv = np.linalg.inv(self.m_rb + self.m_a)
        mm = self.m_rb + self.m_a
        self.w, self.b = m * G, m * G
        gm = R_G[2] - R_B[2]
        w_roll = math.sqrt(self.w * gm / mm[3, 3])
        w_pitch = math.sqrt(self.w * gm / mm[4, 4])
        self.d_lin = np.array([mm[0, 0] / T_SURGE, mm[1, 1] / T_SWAY, mm[2, 2] / T_HEAVE,
                               mm[3, 3] * 2 * ZETA_ROLL * w_roll, mm[4, 4] * 2 * ZETA_PITCH * w_pitch,
                               mm[5, 5] / T_YAW])
        self.s_hull = 0.7 * L * D
        self.ar = D * D / self.s_hull
        self.cl_alpha = math.pi * self.ar / (1 + math.sqrt(1 + (self.ar / 2) ** 2))
        self.cd0 = CD_HULL * math.pi * b * b / self.s_hull

    def derivative(self, eta, nu, act, cmd, v_c, beta_c):
        """(η̇, ν̇, actuator rates) for η, ν, act = [δ_r, δ_s, n], cmd likewise."""
        phi, theta, psi = eta[3], eta[4], eta[5]
        u_c, v_c_b = v_c * math.cos(beta_c - psi), v_c * math.sin(beta_c - psi)
        nu_c = np.array([u_c, v_c_b, 0, 0, 0, 0])
        nu_r = nu - nu_c
        a_c = np.array([nu[5] * v_c_b, -nu[5] * u_c, 0, 0, 0, 0])
        alpha = math.atan2(nu_r[2], nu_r[0])
        u_speed = math.sqrt(nu[0] ** 2 + nu[1] ** 2 + nu[2] ** 2)
        u_r = math.sqrt(nu_r[0] ** 2 + nu_r[1] ** 2 + nu_r[2] ** 2)
        d_r = min(max(act[0], -DELTA_MAX), DELTA_MAX)
        d_s = min(max(act[1], -DELTA_MAX), DELTA_MAX)
        n = min(max(act[2], -N_MAX), N_MAX)
        n_rps = n / 60
        if n_rps > 0:
            j = VA_RATIO * u_speed / (n_rps * D_PROP)
            kt = KT0 + (KT_MAX - KT0) / J_MAX * j
            kq = KQ0 + (KQ_MAX - KQ0) / J_MAX * j
        else:
            kt, kq = KT0, KQ0
        thrust = RHO * D_PROP ** 4 * kt * abs(n_rps) * n_rps
        torque = RHO * D_PROP ** 5 * kq * abs(n_rps) * n_rps
        c_a = coriolis(self.m_a, nu_r)
        for i, k in ((4, 0), (4, 2), (5, 0), (5, 1)):  # no Munk moment
            c_a[i, k] = c_a[k, i] = 0.0
        c = coriolis(self.m_rb, nu_r) + c_a
        d = np.diag(self.d_lin)
        fade = math.exp(-3 * u_r)
        d[0, 0] *= fade
        d[1, 1] *= fade
        q_area = 0.5 * RHO * u_r ** 2 * self.s_hull
        cl = self.cl_alpha * alpha
        cd = self.cd0 + cl * cl / (math.pi * 0.7 * self.ar)
        f_drag, f_lift = q_area * cd, q_area * cl
        ca, sa = math.cos(alpha), math.sin(alpha)
        tau_liftdrag = np.array([-ca * f_drag + sa * f_lift, 0, -sa * f_drag - ca * f_lift, 0, 0, 0])
        dx = L / 20
        y_cf = n_cf = 0.0
        for i in range(21):
            x_i = -L / 2 + i * dx
            v_i = nu_r[1] + x_i * nu[5]
            u_cf = abs(v_i) * v_i
            y_cf -= 0.5 * RHO * D * CD_CROSS * dx * u_cf
            n_cf -= 0.5 * RHO * D * CD_CROSS * dx * x_i * u_cf
        tau_crossflow = np.array([0, y_cf, 0, 0, 0, n_cf])
        sp, cp, st, ct = math.sin(phi), math.cos(phi), math.sin(theta), math.cos(theta)
        arm = self.w * R_G - self.b * R_B
        wb = self.w - self.b
        g = np.array([wb * st, -wb * ct * sp, -wb * ct * cp,
                      -arm[1] * ct * cp + arm[2] * ct * sp, arm[2] * st + arm[0] * ct * cp,
                      -arm[0] * ct * sp - arm[1] * st])
        q_h = 0.5 * RHO * (nu_r[0] ** 2 + nu_r[1] ** 2) * 2 * A_FIN
        q_v = 0.5 * RHO * (nu_r[0] ** 2 + nu_r[2] ** 2) * 2 * A_FIN
        y_r, z_s = -q_h * CL_RUDDER * d_r, -q_v * CL_STERN * d_s
        x_fin = -q_h * CL_RUDDER * d_r * d_r - q_v * CL_STERN * d_s * d_s
        tau = np.array([(1 - T_DEDUCT) * thrust + x_fin, y_r, z_s, torque / 10, L / 2 * z_s, -L / 2 * y_r])
        nu_dot = a_c + self.m_inv @ (tau + tau_liftdrag + tau_crossflow - c @ nu_r - d @ nu_r - g)
        cmd_c = [min(max(cmd[0], -DELTA_MAX), DELTA_MAX), min(max(cmd[1], -DELTA_MAX), DELTA_MAX),
                 min(max(cmd[2], -N_MAX), N_MAX)]
        act_dot = np.array([(cmd_c[0] - d_r) / T_FIN, (cmd_c[1] - d_s) / T_FIN, (cmd_c[2] - n) / T_PROP])
        return self.kinematics(eta, nu), nu_dot, act_dot

    @staticmethod
    def kinematics(eta, nu):
        phi, theta, psi = eta[3], eta[4], eta[5]
        cph, sph, cth, sth, cps, sps = (math.cos(phi), math.sin(phi), math.cos(theta), math.sin(theta),
                                        math.cos(psi), math.sin(psi))
        r = np.array([[cps * cth, -sps * cph + cps * sth * sph, sps * sph + cps * cph * sth],
                      [sps * cth, cps * cph + sph * sth * sps, -cps * sph + sth * sps * cph],
                      [-sth, cth * sph, cth * cph]])
        t = np.array([[1, sph * sth / cth, cph * sth / cth], [0, cph, -sph], [0, sph / cth, cph / cth]])
        return np.concatenate((r @ nu[0:3], t @ nu[3:6]))

    def euler_step(self, eta, nu, act, cmd, v_c, beta_c, dt):
        """One forward-Euler step: ν and the actuators first, then η with the new ν."""
        _, nu_dot, act_dot = self.derivative(eta, nu, act, cmd, v_c, beta_c)
        nu = nu + dt * nu_dot
        act = act + dt * act_dot
        eta = eta + dt * self.kinematics(eta, nu)
        return eta, nu, act


def check(model, path):
    worst = 0.0
    with open(path, newline="") as f:
        for row in csv.DictReader(f):
            v = {k: float(x) for k, x in row.items()}
            eta = np.array([v[k] for k in ("x", "y", "z", "phi", "theta", "psi")])
            nu = np.array([v[k] for k in ("u", "v", "w", "p", "q", "r")])
            act = [v["delta_r"], v["delta_s"], v["n"]]
            cmd = [v["delta_r_c"], v["delta_s_c"], v["n_c"]]
            _, nu_dot, _ = model.derivative(eta, nu, act, cmd, v["V_c"], v["beta_c_rad"])
            for i, k in enumerate(("u_dot", "v_dot", "w_dot", "p_dot", "q_dot", "r_dot")):
                worst = max(worst, abs(nu_dot[i] - v[k]) / max(abs(v[k]), 1e-3))
    return worst


def main():
    model = Remus100()
    sample = sys.argv[1] if len(sys.argv) > 1 else "tests/sim/plant/data/remus100-dynamics-sample.csv"
    worst = check(model, sample)
    print(f"largest relative deviation of nu_dot from the reference rows: {worst:.2e}")
    if worst > 1e-9:
        sys.exit("the NumPy model does not reproduce the reference rows")
    steps, best = 20_000, float("inf")
    for _ in range(5):
        eta, nu = np.array([0.0, 0.0, 5.0, 0.0, 0.0, 0.0]), np.array([1.3, 0.0, 0.0, 0.0, 0.0, 0.0])
        act, cmd = np.array([0.0, 0.0, 1000.0]), [0.05, -0.02, 1000.0]
        t = time.process_time()
        for _ in range(steps):
            eta, nu, act = model.euler_step(eta, nu, act, cmd, 0.0, 0.0, 0.02)
        best = min(best, time.process_time() - t)
    print(f"NumPy Euler step: {best / steps * 1e6:.1f} us CPU ({steps / best:,.0f} steps/s)")


if __name__ == "__main__":
    main()
