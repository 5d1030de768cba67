#!/usr/bin/python3
"""Writes the malformed-input corpus: tests/corpus/urdf/*.urdf, tests/corpus/yaml/*.yaml and,
in each folder, generated.tsv (one row per case: file, loader, expected outcome, message part).

    /usr/bin/python3 tests/corpus/generate_corpus.py

Outcomes: "ok" (loads), "error" (std::invalid_argument whose message contains the given part),
"open" (a known defect of the current loader: recorded and counted, not yet enforced). Cases
added by hand go into a folder's cases.tsv (same columns), which this script never touches.
"""
import os
import pathlib

HERE = pathlib.Path(__file__).resolve().parent
ROOT = HERE.parent.parent
TRON1 = (ROOT / "models" / "tron1" / "tron1.urdf").read_text()

INERTIAL = ('<inertial><origin xyz="0 0 0" rpy="0 0 0"/><mass value="{m}"/>'
            '<inertia ixx="{i}" ixy="0" ixz="0" iyy="{i}" iyz="0" izz="{i}"/></inertial>')


def two_link(base_mass="1", arm_mass="1", arm_inertia="0.1", joint_type="revolute",
             origin='xyz="0 0 0.1" rpy="0 0 0"', axis='xyz="0 0 1"',
             limit='lower="-1" upper="1" effort="1" velocity="1"', extra="", arm_extra=""):
    lim = f"<limit {limit}/>" if limit is not None else ""
    return (f'<robot name="two_link">\n'
            f'  <link name="base">{INERTIAL.format(m=base_mass, i="0.1")}</link>\n'
            f'  <link name="arm">{INERTIAL.format(m=arm_mass, i=arm_inertia)}{arm_extra}</link>\n'
            f'  <joint name="shoulder" type="{joint_type}"><origin {origin}/>'
            f'<parent link="base"/><child link="arm"/><axis {axis}/>{lim}</joint>\n'
            f'{extra}</robot>\n')


def tron1(old, new):
    assert TRON1.count(old) == 1, old
    return TRON1.replace(old, new)


BASE_MASS = '<mass value="9.585"/>'
IMU_MASS = '<mass value="0.01"/>'
BASE_INERTIA = 'ixx="0.140110479"'
BASE_COM = '<origin xyz="0.04576 0.00014 -0.16398" rpy="0 0 0"/>'
IMU_INERTIA = '<inertia ixx="1e-06" ixy="0" ixz="0" iyy="1e-06" iyz="0" izz="1e-06"/>'
ABAD_L_ORIGIN = '<origin xyz="0.05556 0.105 -0.2602" rpy="0 0 0"/>'


def chain(n):
    links = "".join(f'<link name="l{k}">{INERTIAL.format(m="1", i="0.1")}</link>\n'
                    for k in range(n))
    joints = "".join(f'<joint name="j{k}" type="continuous"><parent link="l{k - 1}"/>'
                     f'<child link="l{k}"/><axis xyz="0 0 1"/></joint>\n' for k in range(1, n))
    return f'<robot name="chain">\n{links}{joints}</robot>\n'


# (name, loader, outcome, message part, content: str or bytes)
URDF = [
    ("ok_tron1", "urdf", "ok", "", TRON1),
    ("ok_two_link", "urdf", "ok", "", two_link()),
    ("ok_plus_sign_and_exponent", "urdf", "ok", "", two_link(arm_mass="+1.0e0")),
    ("ok_chain_100", "urdf", "ok", "", chain(100)),
    # unreadable numbers (urdfdom reads them as 0 and goes on)
    ("tron1_torso_mass_comma", "urdf", "error", "'value' \"9,585\"",
     tron1(BASE_MASS, '<mass value="9,585"/>')),
    ("tron1_torso_mass_comma_trb", "urdf_trb", "error", "'value' \"9,585\"",
     tron1(BASE_MASS, '<mass value="9,585"/>')),
    ("tron1_torso_mass_abc", "urdf", "error", "link 'base_Link': <inertial><mass> attribute 'value'",
     tron1(BASE_MASS, '<mass value="abc"/>')),
    ("tron1_torso_mass_nan", "urdf", "error", "\"nan\" is not a finite",
     tron1(BASE_MASS, '<mass value="nan"/>')),
    ("tron1_torso_inertia_nan", "urdf", "error", "attribute 'ixx' \"nan\"",
     tron1(BASE_INERTIA, 'ixx="nan"')),
    ("tron1_torso_com_nan", "urdf", "error", "<inertial><origin> attribute 'xyz'",
     tron1(BASE_COM, '<origin xyz="0.04576 nan -0.16398" rpy="0 0 0"/>')),
    ("tron1_imu_mass_inf", "urdf", "error", "link 'limx_imu': <inertial><mass> attribute 'value'",
     tron1(IMU_MASS, '<mass value="inf"/>')),
    ("tron1_imu_inertia_nan", "urdf", "error", "link 'limx_imu'",
     tron1(IMU_INERTIA, IMU_INERTIA.replace('izz="1e-06"', 'izz="NaN"'))),
    ("tron1_abad_origin_1e308", "urdf", "error", "joint 'abad_L_Joint': <origin> attribute 'xyz'",
     tron1(ABAD_L_ORIGIN, '<origin xyz="1e308 0.105 -0.2602" rpy="0 0 0"/>')),
    ("mass_hex", "urdf", "error", "\"0x10\" is not a finite", two_link(arm_mass="0x10")),
    ("mass_spaces", "urdf", "error", "holds", two_link(arm_mass=" 2 2")),
    ("mass_empty", "urdf", "error", "holds 0 numbers", two_link(arm_mass="")),
    ("mass_overflow", "urdf", "error", "\"1e400\" is not a finite", two_link(arm_mass="1e400")),
    ("mass_too_large", "urdf", "error", "outside [0, 1e+06]", two_link(arm_mass="1e7")),
    ("mass_negative", "urdf", "error", "outside [0,", two_link(arm_mass="-1")),
    ("mass_zero_moving", "urdf", "error", "link 'arm'", two_link(arm_mass="0")),
    ("inertia_triangle", "urdf", "error", "triangle",
     two_link().replace('izz="0.1"/></inertial></link>\n  <joint',
                        'izz="0.5"/></inertial></link>\n  <joint')),
    ("inertia_negative", "urdf", "error", "inertia", two_link(arm_inertia="-0.1")),
    ("origin_two_values", "urdf", "error", "holds 2 numbers, expected 3",
     two_link(origin='xyz="0 0" rpy="0 0 0"')),
    ("origin_rpy_inf", "urdf", "error", "<origin> attribute 'rpy'",
     two_link(origin='xyz="0 0 0" rpy="0 inf 0"')),
    ("origin_tab_separated", "urdf", "error", "attribute 'xyz'",
     two_link(origin='xyz="0\t0\t0" rpy="0 0 0"')),
    ("axis_zero", "urdf", "error", "<axis> attribute 'xyz' of joint 'shoulder'",
     two_link(axis='xyz="0 0 0"')),
    ("axis_nan", "urdf", "error", "joint 'shoulder': <axis> attribute 'xyz'",
     two_link(axis='xyz="nan 0 1"')),
    ("limit_lower_text", "urdf", "error", "<limit> attribute 'lower'",
     two_link(limit='lower="low" upper="1" effort="1" velocity="1"')),
    ("limit_lower_above_upper", "urdf", "error", "lower 1 > upper -1",
     two_link(limit='lower="1" upper="-1" effort="1" velocity="1"')),
    ("limit_effort_negative", "urdf", "error", "<limit> attribute 'effort'",
     two_link(limit='lower="-1" upper="1" effort="-1" velocity="1"')),
    ("limit_velocity_inf", "urdf", "error", "<limit> attribute 'velocity'",
     two_link(limit='lower="-1" upper="1" effort="1" velocity="inf"')),
    ("limit_missing_revolute", "urdf", "error", "parse failed", two_link(limit=None)),
    ("collision_box_negative", "urdf", "error", "<collision><geometry><box> attribute 'size'",
     two_link(arm_extra='<collision><geometry><box size="0.1 -0.1 0.1"/></geometry></collision>')),
    ("collision_cylinder_nan", "urdf", "error", "attribute 'radius'",
     two_link(arm_extra='<collision><geometry><cylinder radius="nan" length="0.1"/>'
                        '</geometry></collision>')),
    ("visual_color_text", "urdf", "error", "attribute 'rgba'",
     two_link(arm_extra='<visual><geometry><sphere radius="0.1"/></geometry>'
                        '<material name="m"><color rgba="red"/></material></visual>')),
    # structure
    ("joint_type_unknown", "urdf", "error", "parse failed", two_link(joint_type="hinge")),
    ("joint_type_floating", "urdf", "error", "floating", two_link(joint_type="floating")),
    ("joint_type_planar", "urdf", "error", "planar", two_link(joint_type="planar")),
    ("joint_mimic", "urdf", "error", "mimic",
     two_link(extra='', limit='lower="-1" upper="1" effort="1" velocity="1"/>'
                              '<mimic joint="shoulder" multiplier="1" offset="0"')),
    ("joint_unknown_child", "urdf", "error", "parse failed",
     two_link().replace('<child link="arm"/>', '<child link="nowhere"/>')),
    ("link_two_parents", "urdf", "error", "child of two joints",
     two_link(extra=f'  <link name="other">{INERTIAL.format(m="1", i="0.1")}</link>\n'
                    '  <joint name="j2" type="fixed"><parent link="base"/><child link="other"/></joint>\n'
                    '  <joint name="j3" type="fixed"><parent link="other"/><child link="arm"/></joint>\n')),
    ("joint_self_loop", "urdf", "error", "cycle through link 'arm'",
     two_link().replace('<parent link="base"/>', '<parent link="arm"/>')),
    ("joint_cycle", "urdf", "error", "joints form a cycle",
     two_link(extra='  <joint name="back" type="fixed"><parent link="arm"/><child link="base"/></joint>\n')),
    ("two_roots", "urdf", "error", "parse failed",
     two_link(extra=f'  <link name="island">{INERTIAL.format(m="1", i="0.1")}</link>\n')),
    ("base_fixed_to_world", "urdf", "error", "root link is 'world'",
     two_link(extra='  <link name="world"/>\n  <joint name="world_joint" type="fixed">'
                    '<parent link="world"/><child link="base"/></joint>\n')),
    # document
    ("doctype", "urdf", "error", "DOCTYPE", '<?xml version="1.0"?>\n<!DOCTYPE robot>\n' + two_link()),
    ("doctype_entity", "urdf", "error", "DOCTYPE",
     '<?xml version="1.0"?>\n<!DOCTYPE robot [ <!ENTITY m "1"> ]>\n' + two_link(arm_mass="&m;")),
    ("not_xml", "urdf", "error", "not well-formed XML", "this is not XML\n"),
    ("empty", "urdf", "error", "URDF", ""),
    ("truncated", "urdf", "error", "not well-formed XML", two_link()[:200]),
    ("no_robot", "urdf", "error", "no <robot>", "<robo name=\"x\"><link name=\"a\"/></robo>\n"),
    ("two_robots", "urdf", "error", "more than one <robot>", two_link() + two_link()),
    ("nul_byte", "urdf", "error", "NUL", two_link().encode().replace(b"two_link", b"two\0link")),
    ("nested_1000", "urdf", "error", "nested deeper than 64",
     '<robot name="deep">' + "<a>" * 1000 + "</a>" * 1000 + "</robot>\n"),
    ("links_1025", "urdf", "error", "more than 1024 <link>",
     '<robot name="many">' + "".join(f'<link name="l{k}"/>' for k in range(1025)) + "</robot>\n"),
]

NMPC_OK = "horizon: 20\ndt: 0.05\n"
YAML = [
    ("ok_nmpc", "nmpc", "ok", "", NMPC_OK),
    ("ok_nmpc_section", "nmpc", "ok", "", "nmpc:\n  horizon: 20\n"),
    ("ok_wbc", "wbc", "ok", "", "wbc:\n  w_torque: 0.001\n"),
    ("ok_empty", "nmpc", "ok", "", ""),
    ("nmpc_unknown_key", "nmpc", "error", "key 'horizn': unknown key", "horizn: 20\n"),
    ("nmpc_horizon_text", "nmpc", "error", "key 'horizon'", "horizon: twenty\n"),
    ("nmpc_horizon_fraction", "nmpc", "error", "key 'horizon'", "horizon: 2.5\n"),
    ("nmpc_horizon_list", "nmpc", "error", "key 'horizon'", "horizon: [1, 2]\n"),
    ("nmpc_dt_nan", "nmpc", "error", "dt", "dt: .nan\n"),
    ("nmpc_dt_negative", "nmpc", "error", "dt", "dt: -0.05\n"),
    ("nmpc_model_unknown", "nmpc", "error", "expected one of", "model: full\n"),
    ("nmpc_section_scalar", "nmpc", "error", "key 'weights'", "weights: 3\n"),
    ("nmpc_nested_unknown", "nmpc", "error", "key 'limits.nope'", "limits:\n  nope: 1\n"),
    ("nmpc_not_a_map", "nmpc", "error", "not a map", "- 1\n- 2\n"),
    ("nmpc_syntax", "nmpc", "error", "YAML parse error", "horizon: [20\n"),
    ("nmpc_tab_indent", "nmpc", "error", "NmpcConfig", "limits:\n\tnope: 1\n"),
    ("wbc_vector_length", "wbc", "error", "key 'kp_torso_position'", "kp_torso_position: [1, 2]\n"),
    ("wbc_frames_one", "wbc", "error", "key 'wheel_frames'", "wheel_frames: [wheel_L_Link]\n"),
    ("wbc_bool_text", "wbc", "error", "key 'qp_warm_start'", "qp_warm_start: maybe\n"),
    ("wbc_weight_negative", "wbc", "error", "w_torque", "w_torque: -1\n"),
    ("nmpc_key_is_list", "nmpc", "error", "a key is a list or map", "[1, 2]: 3\n"),
    ("nmpc_key_is_map", "nmpc", "error", "a key is a list or map", "{a: 1}: 3\n"),
    ("nmpc_duplicate_key", "nmpc", "error", "key 'horizon': duplicate key (line 2)",
     "horizon: 20\nhorizon: 30\n"),
    ("nmpc_duplicate_nested_key", "nmpc", "error", "key 'weights.grf': duplicate key",
     "weights:\n  grf: 1\n  grf: 2\n"),
    ("nmpc_duplicate_section", "nmpc", "error", "key 'nmpc': duplicate key",
     "nmpc:\n  dt: 0.01\nnmpc:\n  dt: 0.02\n"),
    ("nmpc_tol_inf", "nmpc", "error", "key 'tol'", "tol: .inf\n"),
    ("nmpc_horizon_huge", "nmpc", "error", "key 'horizon'", "horizon: 100000\n"),
    ("nmpc_ground_height_nan", "nmpc", "error", "key 'limits.ground_height'", "limits:\n  ground_height: .nan\n"),
    ("nmpc_riccati_kappa_mu", "nmpc", "error", "key 'riccati.kappa_mu'", "riccati:\n  kappa_mu: 2\n"),
    ("nmpc_riccati_pivot_tol_nan", "nmpc", "error", "key 'riccati.pivot_tol'",
     "riccati:\n  pivot_tol: .nan\n"),
    ("nmpc_ipopt_solver_empty", "nmpc", "error", "key 'ipopt.linear_solver'",
     "ipopt:\n  linear_solver: ''\n"),
    ("wbc_frames_duplicate", "wbc", "error", "the two wheels must differ",
     "wheel_frames: [wheel_L_Link, wheel_L_Link]\n"),
    ("wbc_frame_is_base", "wbc", "error", "must not be the base frame",
     "wheel_frames: [base_Link, wheel_R_Link]\n"),
    ("wbc_duplicate_key", "wbc", "error", "key 'w_torque': duplicate key",
     "w_torque: 0.001\nw_torque: 0.002\n"),
    ("wbc_qp_iterations_huge", "wbc", "error", "key 'qp_max_iterations'", "qp_max_iterations: 1e12\n"),
]


def write(folder, ext, cases):
    folder.mkdir(parents=True, exist_ok=True)
    for old in folder.glob("*." + ext):
        if not (folder / "cases.tsv").exists() or old.name not in (folder / "cases.tsv").read_text():
            old.unlink()
    rows = ["# file\tloader\toutcome\tmessage part (written by generate_corpus.py; do not edit)"]
    for name, loader, outcome, part, content in cases:
        path = folder / f"{name}.{ext}"
        data = content if isinstance(content, bytes) else content.encode()
        path.write_bytes(data)
        assert "\t" not in part and "\n" not in part
        rows.append(f"{path.name}\t{loader}\t{outcome}\t{part}")
    (folder / "generated.tsv").write_text("\n".join(rows) + "\n")


write(HERE / "urdf", "urdf", URDF)
write(HERE / "yaml", "yaml", YAML)
print(f"{len(URDF)} URDF cases, {len(YAML)} YAML cases")
