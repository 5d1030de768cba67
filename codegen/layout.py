"""Layout of the runtime parameter array shared by every generated function.

The C++ side fills it from pedi::TrbParams::toArray(); the names become constants
pedi::generated::kP<Name> in include/pedi/generated/param_layout.hpp.
"""

# (name, size, comment)
PARAMS = [
    ("TorsoMass", 1, "m_t [kg]"),
    ("WheelMass", 1, "m_w, each wheel body [kg]"),
    ("WheelSpinInertia", 1, "I_w about the axle [kg m^2]"),
    ("WheelRadius", 1, "r_w [m]"),
    ("Gravity", 1, "g [m/s^2], gravity is -g e_z"),
    ("TorsoInertia", 6, "I_t about COM in torso axes: xx, yy, zz, xy, xz, yz [kg m^2]"),
    ("TorsoInertiaInv", 6, "inverse of I_t, same packing (filled by TrbParams::toArray)"),
    ("AbadPoint0", 3, "point on the left hip-roll axis, torso frame, rel. torso COM [m]"),
    ("AbadPoint1", 3, "same, right leg [m]"),
    ("WheelOffset0", 1, "delta_1: left wheel centre offset along the leg axis [m]"),
    ("WheelOffset1", 1, "delta_2: right wheel [m]"),
    ("TerrainNormal", 3, "unit normal of the contact surface, world"),
    ("ObjectMass", 1, "m_o [kg] (TRBO models)"),
    ("ObjectAxis", 3, "e_o: TRBO-1D slide axis, world, unit"),
    ("OnObject0", 1, "1 if the left wheel presses on the object, else 0"),
    ("OnObject1", 1, "1 if the right wheel presses on the object, else 0"),
]


def offsets():
    out, k = {}, 0
    for name, n, _ in PARAMS:
        out[name] = (k, n)
        k += n
    return out, k
