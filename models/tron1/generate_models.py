#!/usr/bin/env python3
"""Writes tron1.urdf and tron1.xml (robot only) from the tables of docs/tron1.md.

Every number below is restated from docs/tron1.md (which names the public upstream file of each
fact); the section is named next to it. No upstream file
was read or copied. Pure Python (no numpy), run from anywhere:

    python3 models/tron1/generate_models.py

The scene files (scene_*.xml) are hand-written and include tron1.xml.
"""
import math
import os

HERE = os.path.dirname(os.path.abspath(__file__))
HALF_PI = math.pi / 2

# ---- docs/tron1.md sec. 2: inertial parameters of the left side (R = mirror) ------------------------
# name: (mass, com, (ixx, ixy, ixz, iyy, iyz, izz)), COM and inertia in the link frame.
BASE = (9.585, (0.04576, 0.00014, -0.16398),
        (0.140110479, 0.000534939, 0.028184116, 0.110641449, -0.000027278, 0.098944542))
IMU = (0.010, (0.0, 0.0, 0.0), (1e-6, 0.0, 0.0, 1e-6, 0.0, 1e-6))
LEG = {
    "abad": (1.469, (-0.06977, 0.04479, 0.00057),
             (0.001555384, 0.00039778, -0.0000131, 0.00235925, -0.00000098, 0.00208092)),
    "hip": (2.300, (-0.02869, -0.0477, -0.03992),
            (0.01693728, 0.00164703, -0.00923253, 0.02285328, 0.0022024, 0.00933419)),
    "knee": (1.490, (0.11913, 0.01106, -0.20363),
             (0.0132328, -0.00043546, 0.00693569, 0.01766137, 0.00079087, 0.00501698)),
    "wheel": (1.080, (0.00003, 0.00807, -0.00002),
              (0.00515512, 0.00000001, -0.00000097, 0.00974272, -0.00000001, 0.00515400)),
}

# ---- docs/tron1.md sec. 1.1 (joints, left side) and sec. 4 (effort / velocity limits) -----------------
# name: (parent, origin, axis, (lower, upper) or None for continuous, effort, velocity)
JOINTS = [
    ("abad", "base", (0.05556, 0.105, -0.2602), (1, 0, 0), (-0.38397, 1.39626), 80, 15),
    ("hip", "abad", (-0.077, 0.0205, 0.0), (0, 1, 0), (-1.012291, 1.396263), 80, 15),
    ("knee", "hip", (-0.150, -0.0205, -0.25981), (0, -1, 0), (-0.872665, 1.361357), 80, 15),
    # Upstream: revolute with limits +-1e6 (continuous in effect); written as continuous here.
    ("wheel", "knee", (0.150, 0.0435, -0.25981), (0, 1, 0), None, 40, 40),
]
WHEEL_RADIUS = 0.127  # docs/tron1.md sec. 3

# ---- docs/tron1.md sec. 3 (URDF column): collision primitives, left side -----------------------------
# (kind, size, xyz, rpy); box size = full extents, cylinder size = (radius, length)
COLL = {
    "base": [("box", (0.27, 0.26, 0.19), (0.03, 0.0, -0.072), (0, 0, 0))],
    "abad": [("cylinder", (0.05, 0.05), (0.03, 0.0, 0.0), (1.57, 0, 1.57))],
    "hip": [("cylinder", (0.035, 0.15), (-0.10, -0.03, -0.14), (0, 0.53, 0))],
    "knee": [("cylinder", (0.015, 0.26), (0.078, 0.0, -0.12), (0, -0.55, 0))],
    "wheel": [("cylinder", (WHEEL_RADIUS, 0.05), (0.0, 0.00707, 0.0), (HALF_PI, 0, 0))],
}


def num(x):
    if x == 0:
        return "0"
    return repr(float(x))


def vec(v):
    return " ".join(num(x) for x in v)


def mirror_vec(v, m):
    return (v[0], m * v[1], v[2])


def mirror_inertia(I, m):  # y -> -y flips Ixy and Iyz
    ixx, ixy, ixz, iyy, iyz, izz = I
    return (ixx, m * ixy, ixz, iyy, m * iyz, izz)


def mirror_axis(axis, m, name):
    # XACRO mirror rule (docs/tron1.md sec. 1.1): hip axis (0, m, 0), knee (0, -m, 0); abad and wheel
    # axes are the same on both sides.
    if name in ("hip", "knee"):
        return (axis[0], m * axis[1], axis[2])
    return axis


def mirror_limits(lim, m):
    if lim is None or m > 0:
        return lim
    return (-lim[1], -lim[0])


def rpy_quat(r, p, y):
    """URDF rpy (fixed-axis X, then Y, then Z) -> quaternion (w, x, y, z)."""
    cr, sr = math.cos(r / 2), math.sin(r / 2)
    cp, sp = math.cos(p / 2), math.sin(p / 2)
    cy, sy = math.cos(y / 2), math.sin(y / 2)
    return (cr * cp * cy + sr * sp * sy, sr * cp * cy - cr * sp * sy,
            cr * sp * cy + sr * cp * sy, cr * cp * sy - sr * sp * cy)


def principal_axes(I):
    """Symmetric 3x3 inertia (ixx, ixy, ixz, iyy, iyz, izz) -> (principal moments, quaternion
    (w, x, y, z) of the principal frame), by cyclic Jacobi rotations to machine precision."""
    ixx, ixy, ixz, iyy, iyz, izz = I
    A = [[ixx, ixy, ixz], [ixy, iyy, iyz], [ixz, iyz, izz]]
    V = [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]]
    for _ in range(100):
        off = abs(A[0][1]) + abs(A[0][2]) + abs(A[1][2])
        if off == 0.0:
            break
        for p, q in ((0, 1), (0, 2), (1, 2)):
            if A[p][q] == 0.0:
                continue
            theta = (A[q][q] - A[p][p]) / (2.0 * A[p][q])
            t = math.copysign(1.0, theta) / (abs(theta) + math.sqrt(theta * theta + 1.0))
            c = 1.0 / math.sqrt(t * t + 1.0)
            s = t * c
            for k in range(3):  # A <- A J
                akp, akq = A[k][p], A[k][q]
                A[k][p], A[k][q] = c * akp - s * akq, s * akp + c * akq
            for k in range(3):  # A <- J^T A
                apk, aqk = A[p][k], A[q][k]
                A[p][k], A[q][k] = c * apk - s * aqk, s * apk + c * aqk
            for k in range(3):  # V <- V J
                vkp, vkq = V[k][p], V[k][q]
                V[k][p], V[k][q] = c * vkp - s * vkq, s * vkp + c * vkq
    d = [A[0][0], A[1][1], A[2][2]]
    det = (V[0][0] * (V[1][1] * V[2][2] - V[1][2] * V[2][1]) -
           V[0][1] * (V[1][0] * V[2][2] - V[1][2] * V[2][0]) +
           V[0][2] * (V[1][0] * V[2][1] - V[1][1] * V[2][0]))
    if det < 0:
        for k in range(3):
            V[k][2] = -V[k][2]
    # rotation matrix (columns = principal axes) -> quaternion
    m00, m11, m22 = V[0][0], V[1][1], V[2][2]
    tr = m00 + m11 + m22
    if tr > 0:
        S = math.sqrt(tr + 1.0) * 2
        q = (0.25 * S, (V[2][1] - V[1][2]) / S, (V[0][2] - V[2][0]) / S, (V[1][0] - V[0][1]) / S)
    elif m00 > m11 and m00 > m22:
        S = math.sqrt(1.0 + m00 - m11 - m22) * 2
        q = ((V[2][1] - V[1][2]) / S, 0.25 * S, (V[0][1] + V[1][0]) / S, (V[0][2] + V[2][0]) / S)
    elif m11 > m22:
        S = math.sqrt(1.0 + m11 - m00 - m22) * 2
        q = ((V[0][2] - V[2][0]) / S, (V[0][1] + V[1][0]) / S, 0.25 * S, (V[1][2] + V[2][1]) / S)
    else:
        S = math.sqrt(1.0 + m22 - m00 - m11) * 2
        q = ((V[1][0] - V[0][1]) / S, (V[0][2] + V[2][0]) / S, (V[1][2] + V[2][1]) / S, 0.25 * S)
    n = math.sqrt(sum(x * x for x in q))
    return d, tuple(x / n for x in q)


def sides():
    return (("L", 1.0), ("R", -1.0))


# ---------------------------------------------------------------------------------------------
def urdf():
    out = ['<?xml version="1.0"?>\n',
           "<!-- pedipulation's own Tron1 wheel-foot (WF_TRON1A) model, written by\n"
           "     models/tron1/generate_models.py from the facts of docs/tron1.md:\n"
           "     joints sec. 1.1, inertials sec. 2, collision primitives sec. 3 (URDF column),\n"
           "     limits sec. 4. No meshes, no visuals. Provenance: models/tron1/README.md. -->\n",
           '<robot name="wheel_biped">\n']

    def link(name, inertial, colls):
        m, c, I = inertial
        s = f'  <link name="{name}">\n    <inertial>\n'
        s += f'      <origin xyz="{vec(c)}" rpy="0 0 0"/>\n      <mass value="{num(m)}"/>\n'
        s += ('      <inertia ixx="%s" ixy="%s" ixz="%s" iyy="%s" iyz="%s" izz="%s"/>\n'
              % tuple(num(x) for x in I))
        s += "    </inertial>\n"
        for kind, size, xyz, rpy in colls:
            g = (f'<box size="{vec(size)}"/>' if kind == "box" else
                 f'<cylinder radius="{num(size[0])}" length="{num(size[1])}"/>')
            s += (f'    <collision>\n      <origin xyz="{vec(xyz)}" rpy="{vec(rpy)}"/>\n'
                  f"      <geometry>{g}</geometry>\n    </collision>\n")
        return s + "  </link>\n"

    out.append(link("base_Link", BASE, COLL["base"]))
    out.append(link("limx_imu", IMU, []))
    out.append('  <joint name="limx_imu_joint" type="fixed">\n    <origin xyz="0 0 0" rpy="0 0 0"/>\n'
               '    <parent link="base_Link"/>\n    <child link="limx_imu"/>\n  </joint>\n')
    for s, m in sides():
        out.append(f"  <!-- leg {s}: y offsets, Ixy, Iyz mirrored; hip/knee axes and limits "
                   "mirrored (docs/tron1.md sec. 1.1 mirror rule) -->\n")
        for name, parent, origin, axis, lim, effort, vel in JOINTS:
            mass, com, I = LEG[name]
            colls = [(k, sz, mirror_vec(xyz, m), rpy) for k, sz, xyz, rpy in COLL[name]]
            out.append(link(f"{name}_{s}_Link", (mass, mirror_vec(com, m), mirror_inertia(I, m)),
                            colls))
            pl = "base_Link" if parent == "base" else f"{parent}_{s}_Link"
            typ = "continuous" if lim is None else "revolute"
            j = f'  <joint name="{name}_{s}_Joint" type="{typ}">\n'
            j += f'    <origin xyz="{vec(mirror_vec(origin, m))}" rpy="0 0 0"/>\n'
            j += f'    <parent link="{pl}"/>\n    <child link="{name}_{s}_Link"/>\n'
            j += f'    <axis xyz="{vec(mirror_axis(axis, m, name))}"/>\n'
            ml = mirror_limits(lim, m)
            if ml is None:
                j += f'    <limit effort="{effort}" velocity="{vel}"/>\n'
                j += '    <dynamics damping="0" friction="0.01"/>\n'  # docs/tron1.md sec. 1.1 note
            else:
                j += (f'    <limit lower="{num(ml[0])}" upper="{num(ml[1])}" effort="{effort}" '
                      f'velocity="{vel}"/>\n')
            out.append(j + "  </joint>\n")
    for s, _ in sides():
        for name, *_ in JOINTS:
            out.append(f'  <transmission name="{name}_{s}_Trans">\n'
                       "    <type>transmission_interface/SimpleTransmission</type>\n"
                       f'    <joint name="{name}_{s}_Joint">'
                       "<hardwareInterface>hardware_interface/EffortJointInterface"
                       "</hardwareInterface></joint>\n"
                       f'    <actuator name="{name}_{s}_Motor">'
                       "<mechanicalReduction>1</mechanicalReduction></actuator>\n"
                       "  </transmission>\n")
    out.append("</robot>\n")
    return "".join(out)


# ---------------------------------------------------------------------------------------------
def mjcf():
    o = []
    w = o.append
    w("<!-- pedipulation's own Tron1 wheel-foot (WF_TRON1A) MuJoCo model, written by\n"
      "     models/tron1/generate_models.py from docs/tron1.md (same numbers as tron1.urdf;\n"
      "     joint defaults and sensors from its sec. 5 and 8). Robot only: include it from a\n"
      "     scene_*.xml, which adds the ground, objects and the per-pair friction. MuJoCo 2.2.2.\n"
      "     Collision classes (contype/conaffinity): robot 1/0 (no self-collision), wheels 0/0\n"
      "     (they touch only through explicit <contact><pair>), environment 2/1. -->\n")
    w('<mujoco model="wheel_biped">\n')
    w('  <compiler angle="radian" inertiafromgeom="false" balanceinertia="false"/>\n')
    w('  <option timestep="0.001" gravity="0 0 -9.81" integrator="Euler"/>\n')
    w("  <default>\n")
    w('    <joint armature="0.01" damping="0.01"/>\n')  # docs/tron1.md sec. 8
    w('    <geom condim="3" friction="0.6 0.005 0.0001" margin="0.001" contype="1" '
      'conaffinity="0" rgba="0.7 0.7 0.75 1"/>\n')  # docs/tron1.md sec. 3 (MJCF default friction)
    w('    <default class="wheel">\n      <joint frictionloss="0.01"/>\n'
      '      <geom contype="0" conaffinity="0" rgba="0.15 0.15 0.15 1"/>\n    </default>\n')
    w('    <default class="env">\n      <geom contype="2" conaffinity="1" rgba="0.8 0.8 0.8 1"/>\n'
      "    </default>\n")
    w("  </default>\n")

    def inertial(ind, m, c, I):
        # Principal axes computed here to double precision: MuJoCo 2.2.2 compiles fullinertia
        # through an eigendecomposition good to only ~1e-8 relative.
        d, quat = principal_axes(I)
        return (f'{ind}<inertial pos="{vec(c)}" mass="{num(m)}" quat="{vec(quat)}" '
                f'diaginertia="{vec(d)}"/>\n')

    def geom(ind, name, kind, size, xyz, rpy, cls=None):
        q = rpy_quat(*rpy)
        sz = vec(tuple(x / 2 for x in size)) if kind == "box" else vec((size[0], size[1] / 2))
        c = f' class="{cls}"' if cls else ""
        return (f'{ind}<geom name="{name}" type="{kind}"{c} size="{sz}" pos="{vec(xyz)}" '
                f'quat="{vec(q)}"/>\n')

    w("  <worldbody>\n")
    # docs/tron1.md sec. 1.2: base origin 0.9068 m above flat ground at q = 0; spawn slightly higher.
    w('    <body name="base_Link" pos="0 0 0.92">\n')
    w('      <freejoint name="root"/>\n')
    w(inertial("      ", *BASE))
    for kind, size, xyz, rpy in COLL["base"]:
        w(geom("      ", "base_collision", kind, size, xyz, rpy))
    w('      <body name="limx_imu" pos="0 0 0">\n')
    w(inertial("        ", *IMU))
    w('        <site name="imu" pos="0 0 0" size="0.01"/>\n')  # docs/tron1.md sec. 5
    w("      </body>\n")
    for s, m in sides():
        ind = "      "
        for name, parent, origin, axis, lim, effort, vel in JOINTS:
            mass, com, I = LEG[name]
            cls = ' childclass="wheel"' if name == "wheel" else ""
            w(f'{ind}<body name="{name}_{s}_Link" pos="{vec(mirror_vec(origin, m))}"{cls}>\n')
            ind2 = ind + "  "
            ml = mirror_limits(lim, m)
            rng = f' range="{num(ml[0])} {num(ml[1])}" limited="true"' if ml else ' limited="false"'
            w(f'{ind2}<joint name="{name}_{s}_Joint" type="hinge" '
              f'axis="{vec(mirror_axis(axis, m, name))}"{rng}/>\n')
            w(inertial(ind2, mass, mirror_vec(com, m), mirror_inertia(I, m)))
            for k, (kind, size, xyz, rpy) in enumerate(COLL[name]):
                w(geom(ind2, f"{name}_{s}_collision", kind, size, mirror_vec(xyz, m), rpy))
            if name == "wheel":
                w(f'{ind2}<site name="wheel_{s}_centre" pos="0 0 0" size="0.01"/>\n')
            ind = ind2
        for name in reversed([j[0] for j in JOINTS]):
            ind = ind[:-2]
            w(f"{ind}</body>\n")
    w("    </body>\n  </worldbody>\n")
    # docs/tron1.md sec. 4: torque-limited motors, gear 1, ctrlrange +-80 (legs) / +-40 (wheels).
    w("  <actuator>\n")
    for s, _ in sides():
        for name, parent, origin, axis, lim, effort, vel in JOINTS:
            w(f'    <motor name="{name}_{s}_Motor" joint="{name}_{s}_Joint" gear="1" '
              f'ctrllimited="true" ctrlrange="{-effort} {effort}"/>\n')
    w("  </actuator>\n")
    # docs/tron1.md sec. 5: framequat (w, x, y, z), gyro, accelerometer at site imu.
    w("  <sensor>\n")
    w('    <framequat name="quat" objtype="site" objname="imu"/>\n')
    w('    <gyro name="gyro" site="imu"/>\n')
    w('    <accelerometer name="acc" site="imu"/>\n')
    w("  </sensor>\n")
    w("</mujoco>\n")
    return "".join(o)


if __name__ == "__main__":
    with open(os.path.join(HERE, "tron1.urdf"), "w") as f:
        f.write(urdf())
    with open(os.path.join(HERE, "tron1.xml"), "w") as f:
        f.write(mjcf())
    print("wrote tron1.urdf, tron1.xml in", HERE)
