"""Model definitions: TRB 3D, TRBO-1D, and the planar sagittal / frontal TRBO models.

Conventions (docs/model.md): world z up, gravity -g e_z; Theta = [roll,
pitch, yaw] ZYX (R = Rz(yaw) Ry(pitch) Rx(roll)); the state stores Theta_dot; f_i is the leg force
ON THE TORSO, tau_i the motor torque ON THE WHEEL about +a_i; the wheel receives -f_i, the torso
-tau_i a_i and the moment r_i x f_i; lambda_i is the contact force on wheel i.
"""

import sympy as sp

from layout import offsets
from tape import cross, dot, matTvec, matvec


def param_symbols(t):
    """Parameter symbols grouped by layout name (never differentiated)."""
    offs, n = offsets()
    p = t.input("p", n)
    return {name: p[k:k + m] for name, (k, m) in offs.items()}


def rotation(t, roll, pitch, yaw):
    sr, cr = t.let(sp.sin(roll)), t.let(sp.cos(roll))
    sq, cq = t.let(sp.sin(pitch)), t.let(sp.cos(pitch))
    sy, cy = t.let(sp.sin(yaw)), t.let(sp.cos(yaw))
    cysq = t.let(cy * sq)
    sysq = t.let(sy * sq)
    R = [[t.let(cy * cq), t.let(cysq * sr - sy * cr), t.let(cysq * cr + sy * sr)],
         [t.let(sy * cq), t.let(sysq * sr + cy * cr), t.let(sysq * cr - cy * sr)],
         [-sq, t.let(cq * sr), t.let(cq * cr)]]
    return R, (sr, cr, sq, cq)


def wheel_axis(t, R, p_t, p_w, abad, delta):
    """Wheel axis a = R (0, leg axis) from the leg geometry (docs/model.md: eq. 3 for an offset leg plane)."""
    r = t.vec([p_w[k] - p_t[k] for k in range(3)])
    rB = matTvec(t, R, r)
    dy = t.let(rB[1] - abad[1])
    dz = t.let(rB[2] - abad[2])
    d2 = t.let(dy * dy + dz * dz)
    L = t.let(sp.sqrt(d2 - delta * delta))
    inv_d2 = t.let(1 / d2)
    ay = t.let((delta * dy - L * dz) * inv_d2)
    az = t.let((delta * dz + L * dy) * inv_d2)
    a = t.vec([R[k][1] * ay + R[k][2] * az for k in range(3)])
    roll = t.let(sp.atan2(az, ay))  # leg-plane rotation about +x_B (0 at zero hip roll)
    return r, a, roll


def contact_frame(t, a, n):
    """Contact frame of eq. 4: x = (a x n)/|a x n|, y = a, z = x x y."""
    c = cross(t, a, n)
    inv_nc = t.let(1 / sp.sqrt(c[0] * c[0] + c[1] * c[1] + c[2] * c[2]))
    x = t.vec([c[k] * inv_nc for k in range(3)])
    z = cross(t, x, a)
    return x, a, z


def build_trb(t, q, v, u, P):
    """TRB equations of motion qdd = f(x, u, p) (paper eqs. 6-8 with the signs of docs/model.md).

    Returns a dict with the accelerations and the intermediate kinematic quantities.
    """
    m_t = P["TorsoMass"][0]
    m_w = P["WheelMass"][0]
    I_w = P["WheelSpinInertia"][0]
    r_w = P["WheelRadius"][0]
    g = P["Gravity"][0]
    Ixx, Iyy, Izz, Ixy, Ixz, Iyz = P["TorsoInertia"]
    Jxx, Jyy, Jzz, Jxy, Jxz, Jyz = P["TorsoInertiaInv"]
    I = [[Ixx, Ixy, Ixz], [Ixy, Iyy, Iyz], [Ixz, Iyz, Izz]]
    Iinv = [[Jxx, Jxy, Jxz], [Jxy, Jyy, Jyz], [Jxz, Jyz, Jzz]]
    n = P["TerrainNormal"]

    p_t = q[0:3]
    roll, pitch, yaw = q[3:6]
    droll, dpitch, dyaw = v[3:6]
    R, (sr, cr, sq, cq) = rotation(t, roll, pitch, yaw)

    wheels = []
    for i in range(2):
        p_w = q[6 + 4 * i:9 + 4 * i]
        abad = P[f"AbadPoint{i}"]
        delta = P[f"WheelOffset{i}"][0]
        r, a, hip_roll = wheel_axis(t, R, p_t, p_w, abad, delta)
        xh, yh, zh = contact_frame(t, a, n)
        f = u[4 * i:4 * i + 3]
        tau = u[4 * i + 3]
        lam = u[8 + 3 * i:11 + 3 * i]
        wheels.append(dict(p_w=p_w, r=r, a=a, roll=hip_roll, x=xh, y=yh, z=zh, f=f, tau=tau,
                           lam=lam, phi_dot=v[9 + 4 * i], p_w_dot=v[6 + 4 * i:9 + 4 * i]))

    # Torso translation (eq. 6a): f_i act on the torso.
    acc_t = [t.let((wheels[0]["f"][k] + wheels[1]["f"][k]) / m_t) for k in range(3)]
    acc_t[2] = t.let(acc_t[2] - g)

    # Torso rotation (eq. 6b) in body axes: I wB_dot = M_B - wB x I wB.
    M = [0, 0, 0]
    for w in wheels:
        rxf = cross(t, w["r"], w["f"])
        M = [M[k] + rxf[k] - w["tau"] * w["a"][k] for k in range(3)]
    M = t.vec(M)
    M_B = matTvec(t, R, M)
    cqdy = t.let(cq * dyaw)
    wB = t.vec([droll - sq * dyaw, cr * dpitch + sr * cqdy, cr * cqdy - sr * dpitch])
    IwB = matvec(t, I, wB)
    h = cross(t, wB, IwB)
    wB_dot = matvec(t, Iinv, [M_B[k] - h[k] for k in range(3)])
    # wB = E_B(Theta) Theta_dot, so Theta_ddot = E_B^-1 (wB_dot - Edot_B Theta_dot).
    Edot = t.vec([
        -cq * dpitch * dyaw,
        -sr * droll * dpitch + cr * droll * cqdy - sr * sq * dpitch * dyaw,
        -cr * droll * dpitch - sr * droll * cqdy - cr * sq * dpitch * dyaw,
    ])
    zeta = t.vec([wB_dot[k] - Edot[k] for k in range(3)])
    ddyaw = t.let((sr * zeta[1] + cr * zeta[2]) / cq)
    ddroll = t.let(zeta[0] + sq * ddyaw)
    ddpitch = t.let(cr * zeta[1] - sr * zeta[2])

    qdd = acc_t + [ddroll, ddpitch, ddyaw]
    # Wheels (eq. 8): H_w qdd_w = [-f; tau] + S^T lambda - [m_w g e_z; 0], S = [I, -r_w x].
    inv_mw = 1 / m_w
    for w in wheels:
        pdd = [t.let((w["lam"][k] - w["f"][k]) * inv_mw) for k in range(3)]
        pdd[2] = t.let(pdd[2] - g)
        phidd = t.let((w["tau"] - r_w * dot(t, w["x"], w["lam"])) / I_w)
        w["p_w_ddot"], w["phi_ddot"] = pdd, phidd
        qdd += pdd + [phidd]
    return dict(qdd=qdd, R=R, wheels=wheels, r_w=r_w, wB=wB, I=I)


def contact_outputs(t, m, q_syms, v_syms):
    """Per-wheel contact kinematics: axis, frame, contact point, contact velocity (eq. 5)."""
    out = []
    r_w = m["r_w"]
    for w in m["wheels"]:
        p_c = [w["p_w"][k] - r_w * w["z"][k] for k in range(3)]
        v_c = [w["p_w_dot"][k] - r_w * w["phi_dot"] * w["x"][k] for k in range(3)]
        out += list(w["a"]) + list(w["x"]) + list(w["y"]) + list(w["z"]) + p_c + v_c + [w["roll"]]
    return out


CONTACT_BLOCK = [("axis", 3), ("frame_x", 3), ("frame_y", 3), ("frame_z", 3), ("point", 3),
                 ("velocity", 3), ("hip_roll", 1)]


def contact_acc(t, m, q_syms, v_syms):
    """vdot_c = p_w_ddot - r_w phi_ddot x - r_w phi_dot xdot (paper eq. 18); xdot by forward mode."""
    r_w = m["r_w"]
    out = []
    seeds = {qs: vs for qs, vs in zip(q_syms, v_syms)}
    for w in m["wheels"]:
        xdot = t.jvp(w["x"], seeds)
        out += [w["p_w_ddot"][k] - r_w * w["phi_ddot"] * w["x"][k] - r_w * w["phi_dot"] * xdot[k]
                for k in range(3)]
    return out


def contact_force_local(t, m):
    """Contact force in the contact frame, R_c^T lambda_i (the friction pyramid's coordinates)."""
    out = []
    for w in m["wheels"]:
        out += [dot(t, w["x"], w["lam"]), dot(t, w["y"], w["lam"]), dot(t, w["z"], w["lam"])]
    return out


# ---- model instances ---------------------------------------------------------------------
class ModelInstance:
    """Symbols and expressions of one model on its own tape."""

    def __init__(self, t, name, x, u, P, q, v, qdd, nq):
        self.t, self.name, self.x, self.u, self.P = t, name, x, u, P
        self.q, self.v, self.qdd, self.nq = q, v, qdd, nq


def trb(t):
    x = t.input("x", 28)
    u = t.input("u", 14)
    P = param_symbols(t)
    q, v = x[:14], x[14:]
    m = build_trb(t, q, v, u, P)
    inst = ModelInstance(t, "trb", x, u, P, q, v, m["qdd"], 14)
    inst.model = m
    return inst


def trbo1d(t):
    """TRB + object coordinate s_o along e_o (eqs. 21-23): x = [q(14), s_o, qdot(14), sdot_o]."""
    x = t.input("x", 30)
    u = t.input("u", 15)
    P = param_symbols(t)
    q_trb, v_trb = x[0:14], x[15:29]
    m = build_trb(t, q_trb, v_trb, u[:14], P)
    e = P["ObjectAxis"]
    c = [P["OnObject0"][0], P["OnObject1"][0]]
    lam_r = [c[0] * m["wheels"][0]["lam"][k] + c[1] * m["wheels"][1]["lam"][k] for k in range(3)]
    s_dd = t.let((u[14] - dot(t, e, lam_r)) / P["ObjectMass"][0])
    qdd = m["qdd"] + [s_dd]
    inst = ModelInstance(t, "trbo1d", x, u, P, x[0:15], x[15:30], qdd, 15)
    inst.model = m
    inst.object_acc = s_dd
    return inst


def sagittal(t):
    """Sagittal planar TRBO for scooting: both wheels lumped into one body on the object."""
    x = t.input("x", 14)
    u = t.input("u", 6)
    P = param_symbols(t)
    xt, zt, th, xw, zw, phi, xo = x[:7]
    fx, fz, tau, lx, lz, fo = u
    m_t, m_w, I_w = P["TorsoMass"][0], P["WheelMass"][0], P["WheelSpinInertia"][0]
    g, r_w, Iyy = P["Gravity"][0], P["WheelRadius"][0], P["TorsoInertia"][1]
    rx, rz = t.let(xw - xt), t.let(zw - zt)
    qdd = [
        t.let(fx / m_t),
        t.let(fz / m_t - g),
        t.let((rz * fx - rx * fz - tau) / Iyy),  # (r x f)_y - tau a_y with a = +y
        t.let((lx - fx) / (2 * m_w)),
        t.let((lz - fz) / (2 * m_w) - g),
        t.let((tau - r_w * lx) / (2 * I_w)),
        t.let((fo - lx) / P["ObjectMass"][0]),
    ]
    return ModelInstance(t, "sagittal", x, u, P, x[:7], x[7:], qdd, 7)


def frontal(t):
    """Frontal planar TRBO for lateral sliding: torso (y, z, roll), wheels (y, z), object y_o."""
    x = t.input("x", 16)
    u = t.input("u", 9)
    P = param_symbols(t)
    yt, zt, ro = x[0:3]
    w = [(x[3], x[4]), (x[5], x[6])]
    f = [(u[0], u[1]), (u[2], u[3])]
    lam = [(u[4], u[5]), (u[6], u[7])]
    fo = u[8]
    m_t, m_w, g, Ixx = P["TorsoMass"][0], P["WheelMass"][0], P["Gravity"][0], P["TorsoInertia"][0]
    c = [P["OnObject0"][0], P["OnObject1"][0]]
    moment = 0
    for i in range(2):
        ry, rz = t.let(w[i][0] - yt), t.let(w[i][1] - zt)
        moment += ry * f[i][1] - rz * f[i][0]  # (r x f)_x
    qdd = [t.let((f[0][0] + f[1][0]) / m_t), t.let((f[0][1] + f[1][1]) / m_t - g),
           t.let(moment / Ixx)]
    for i in range(2):
        qdd += [t.let((lam[i][0] - f[i][0]) / m_w), t.let((lam[i][1] - f[i][1]) / m_w - g)]
    qdd.append(t.let((fo - c[0] * lam[0][0] - c[1] * lam[1][0]) / P["ObjectMass"][0]))
    return ModelInstance(t, "frontal", x, u, P, x[:8], x[8:], qdd, 8)
