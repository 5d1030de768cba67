<robot name="chain">
<link name="l0"><inertial><origin xyz="0 0 0" rpy="0 0 0"/><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<link name="l1"><inertial><origin xyz="0 0 0" rpy="0 0 0"/><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<link name="l2"><inertial><origin xyz="0 0 0" rpy="0 0 0"/><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<link name="l3"><inertial><origin xyz="0 0 0" rpy="0 0 0"/><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<link name="l4"><inertial><origin xyz="0 0 0" rpy="0 0 0"/><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<link name="l5"><inertial><origin xyz="0 0 0" rpy="0 0 0"/><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<link name="l6"><inertial><origin xyz="0 0 0" rpy="0 0 0"/><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<link name="l7"><inertial><origin xyz="0 0 0" rpy="0 0 0"/><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<link name="l8"><inertial><origin xyz="0 0 0" rpy="0 0 0"/><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<link name="l9"><inertial><origin xyz="0 0 0" rpy="0 0 0"/><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<link name="l10"><inertial><origin xyz="0 0 0" rpy="0 0 0"/><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<link name="l11"><inertial><origin xyz="0 0 0" rpy="0 0 0"/><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<link name="l12"><inertial><origin xyz="0 0 0" rpy="0 0 0"/><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<link name="l13"><inertial><origin xyz="0 0 0" rpy="0 0 0"/><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<link name="l14"><inertial><origin xyz="0 0 0" rpy="0 0 0"/><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<link name="l15"><inertial><origin xyz="0 0 0" rpy="0 0 0"/><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<link name="l16"><inertial><origin xyz="0 0 0" rpy="0 0 0"/><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<link name="l17"><inertial><origin xyz="0 0 0" rpy="0 0 0"/><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<link name="l18"><inertial><origin xyz="0 0 0" rpy="0 0 0"/><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<link name="l19"><inertial><origin xyz="0 0 0" rpy="0 0 0"/><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<link name="l20"><inertial><origin xyz="0 0 0" rpy="0 0 0"/><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<link name="l21"><inertial><origin xyz="0 0 0" rpy="0 0 0"/><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<link name="l22"><inertial><origin xyz="0 0 0" rpy="0 0 0"/><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<link name="l23"><inertial><origin xyz="0 0 0" rpy="0 0 0"/><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<link name="l24"><inertial><origin xyz="0 0 0" rpy="0 0 0"/><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<link name="l25"><inertial><origin xyz="0 0 0" rpy="0 0 0"/><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<link name="l26"><inertial><origin xyz="0 0 0" rpy="0 0 0"/><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<link name="l27"><inertial><origin xyz="0 0 0" rpy="0 0 0"/><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<link name="l28"><inertial><origin xyz="0 0 0" rpy="0 0 0"/><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<link name="l29"><inertial><origin xyz="0 0 0" rpy="0 0 0"/><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<link name="l30"><inertial><origin xyz="0 0 0" rpy="0 0 0"/><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<link name="l31"><inertial><origin xyz="0 0 0" rpy="0 0 0"/><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<link name="l32"><inertial><origin xyz="0 0 0" rpy="0 0 0"/><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<link name="l33"><inertial><origin xyz="0 0 0" rpy="0 0 0"/><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<link name="l34"><inertial><origin xyz="0 0 0" rpy="0 0 0"/><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<link name="l35"><inertial><origin xyz="0 0 0" rpy="0 0 0"/><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<link name="l36"><inertial><origin xyz="0 0 0" rpy="0 0 0"/><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<link name="l37"><inertial><origin xyz="0 0 0" rpy="0 0 0"/><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<link name="l38"><inertial><origin xyz="0 0 0" rpy="0 0 0"/><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<link name="l39"><inertial><origin xyz="0 0 0" rpy="0 0 0"/><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<link name="l40"><inertial><origin xyz="0 0 0" rpy="0 0 0"/><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<link name="l41"><inertial><origin xyz="0 0 0" rpy="0 0 0"/><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<link name="l42"><inertial><origin xyz="0 0 0" rpy="0 0 0"/><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<link name="l43"><inertial><origin xyz="0 0 0" rpy="0 0 0"/><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<link name="l44"><inertial><origin xyz="0 0 0" rpy="0 0 0"/><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<link name="l45"><inertial><origin xyz="0 0 0" rpy="0 0 0"/><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<link name="l46"><inertial><origin xyz="0 0 0" rpy="0 0 0"/><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<link name="l47"><inertial><origin xyz="0 0 0" rpy="0 0 0"/><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<link name="l48"><inertial><origin xyz="0 0 0" rpy="0 0 0"/><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<link name="l49"><inertial><origin xyz="0 0 0" rpy="0 0 0"/><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<link name="l50"><inertial><origin xyz="0 0 0" rpy="0 0 0"/><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<link name="l51"><inertial><origin xyz="0 0 0" rpy="0 0 0"/><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<link name="l52"><inertial><origin xyz="0 0 0" rpy="0 0 0"/><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<link name="l53"><inertial><origin xyz="0 0 0" rpy="0 0 0"/><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<link name="l54"><inertial><origin xyz="0 0 0" rpy="0 0 0"/><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<link name="l55"><inertial><origin xyz="0 0 0" rpy="0 0 0"/><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<link name="l56"><inertial><origin xyz="0 0 0" rpy="0 0 0"/><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<link name="l57"><inertial><origin xyz="0 0 0" rpy="0 0 0"/><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<link name="l58"><inertial><origin xyz="0 0 0" rpy="0 0 0"/><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<link name="l59"><inertial><origin xyz="0 0 0" rpy="0 0 0"/><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<link name="l60"><inertial><origin xyz="0 0 0" rpy="0 0 0"/><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<link name="l61"><inertial><origin xyz="0 0 0" rpy="0 0 0"/><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<link name="l62"><inertial><origin xyz="0 0 0" rpy="0 0 0"/><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<link name="l63"><inertial><origin xyz="0 0 0" rpy="0 0 0"/><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<link name="l64"><inertial><origin xyz="0 0 0" rpy="0 0 0"/><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<link name="l65"><inertial><origin xyz="0 0 0" rpy="0 0 0"/><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<link name="l66"><inertial><origin xyz="0 0 0" rpy="0 0 0"/><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<link name="l67"><inertial><origin xyz="0 0 0" rpy="0 0 0"/><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<link name="l68"><inertial><origin xyz="0 0 0" rpy="0 0 0"/><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<link name="l69"><inertial><origin xyz="0 0 0" rpy="0 0 0"/><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<link name="l70"><inertial><origin xyz="0 0 0" rpy="0 0 0"/><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<link name="l71"><inertial><origin xyz="0 0 0" rpy="0 0 0"/><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<link name="l72"><inertial><origin xyz="0 0 0" rpy="0 0 0"/><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<link name="l73"><inertial><origin xyz="0 0 0" rpy="0 0 0"/><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<link name="l74"><inertial><origin xyz="0 0 0" rpy="0 0 0"/><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<link name="l75"><inertial><origin xyz="0 0 0" rpy="0 0 0"/><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<link name="l76"><inertial><origin xyz="0 0 0" rpy="0 0 0"/><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<link name="l77"><inertial><origin xyz="0 0 0" rpy="0 0 0"/><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<link name="l78"><inertial><origin xyz="0 0 0" rpy="0 0 0"/><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<link name="l79"><inertial><origin xyz="0 0 0" rpy="0 0 0"/><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<link name="l80"><inertial><origin xyz="0 0 0" rpy="0 0 0"/><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<link name="l81"><inertial><origin xyz="0 0 0" rpy="0 0 0"/><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<link name="l82"><inertial><origin xyz="0 0 0" rpy="0 0 0"/><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<link name="l83"><inertial><origin xyz="0 0 0" rpy="0 0 0"/><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<link name="l84"><inertial><origin xyz="0 0 0" rpy="0 0 0"/><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<link name="l85"><inertial><origin xyz="0 0 0" rpy="0 0 0"/><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<link name="l86"><inertial><origin xyz="0 0 0" rpy="0 0 0"/><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<link name="l87"><inertial><origin xyz="0 0 0" rpy="0 0 0"/><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<link name="l88"><inertial><origin xyz="0 0 0" rpy="0 0 0"/><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<link name="l89"><inertial><origin xyz="0 0 0" rpy="0 0 0"/><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<link name="l90"><inertial><origin xyz="0 0 0" rpy="0 0 0"/><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<link name="l91"><inertial><origin xyz="0 0 0" rpy="0 0 0"/><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<link name="l92"><inertial><origin xyz="0 0 0" rpy="0 0 0"/><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<link name="l93"><inertial><origin xyz="0 0 0" rpy="0 0 0"/><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<link name="l94"><inertial><origin xyz="0 0 0" rpy="0 0 0"/><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<link name="l95"><inertial><origin xyz="0 0 0" rpy="0 0 0"/><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<link name="l96"><inertial><origin xyz="0 0 0" rpy="0 0 0"/><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<link name="l97"><inertial><origin xyz="0 0 0" rpy="0 0 0"/><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<link name="l98"><inertial><origin xyz="0 0 0" rpy="0 0 0"/><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<link name="l99"><inertial><origin xyz="0 0 0" rpy="0 0 0"/><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="j1" type="continuous"><parent link="l0"/><child link="l1"/><axis xyz="0 0 1"/></joint>
<joint name="j2" type="continuous"><parent link="l1"/><child link="l2"/><axis xyz="0 0 1"/></joint>
<joint name="j3" type="continuous"><parent link="l2"/><child link="l3"/><axis xyz="0 0 1"/></joint>
<joint name="j4" type="continuous"><parent link="l3"/><child link="l4"/><axis xyz="0 0 1"/></joint>
<joint name="j5" type="continuous"><parent link="l4"/><child link="l5"/><axis xyz="0 0 1"/></joint>
<joint name="j6" type="continuous"><parent link="l5"/><child link="l6"/><axis xyz="0 0 1"/></joint>
<joint name="j7" type="continuous"><parent link="l6"/><child link="l7"/><axis xyz="0 0 1"/></joint>
<joint name="j8" type="continuous"><parent link="l7"/><child link="l8"/><axis xyz="0 0 1"/></joint>
<joint name="j9" type="continuous"><parent link="l8"/><child link="l9"/><axis xyz="0 0 1"/></joint>
<joint name="j10" type="continuous"><parent link="l9"/><child link="l10"/><axis xyz="0 0 1"/></joint>
<joint name="j11" type="continuous"><parent link="l10"/><child link="l11"/><axis xyz="0 0 1"/></joint>
<joint name="j12" type="continuous"><parent link="l11"/><child link="l12"/><axis xyz="0 0 1"/></joint>
<joint name="j13" type="continuous"><parent link="l12"/><child link="l13"/><axis xyz="0 0 1"/></joint>
<joint name="j14" type="continuous"><parent link="l13"/><child link="l14"/><axis xyz="0 0 1"/></joint>
<joint name="j15" type="continuous"><parent link="l14"/><child link="l15"/><axis xyz="0 0 1"/></joint>
<joint name="j16" type="continuous"><parent link="l15"/><child link="l16"/><axis xyz="0 0 1"/></joint>
<joint name="j17" type="continuous"><parent link="l16"/><child link="l17"/><axis xyz="0 0 1"/></joint>
<joint name="j18" type="continuous"><parent link="l17"/><child link="l18"/><axis xyz="0 0 1"/></joint>
<joint name="j19" type="continuous"><parent link="l18"/><child link="l19"/><axis xyz="0 0 1"/></joint>
<joint name="j20" type="continuous"><parent link="l19"/><child link="l20"/><axis xyz="0 0 1"/></joint>
<joint name="j21" type="continuous"><parent link="l20"/><child link="l21"/><axis xyz="0 0 1"/></joint>
<joint name="j22" type="continuous"><parent link="l21"/><child link="l22"/><axis xyz="0 0 1"/></joint>
<joint name="j23" type="continuous"><parent link="l22"/><child link="l23"/><axis xyz="0 0 1"/></joint>
<joint name="j24" type="continuous"><parent link="l23"/><child link="l24"/><axis xyz="0 0 1"/></joint>
<joint name="j25" type="continuous"><parent link="l24"/><child link="l25"/><axis xyz="0 0 1"/></joint>
<joint name="j26" type="continuous"><parent link="l25"/><child link="l26"/><axis xyz="0 0 1"/></joint>
<joint name="j27" type="continuous"><parent link="l26"/><child link="l27"/><axis xyz="0 0 1"/></joint>
<joint name="j28" type="continuous"><parent link="l27"/><child link="l28"/><axis xyz="0 0 1"/></joint>
<joint name="j29" type="continuous"><parent link="l28"/><child link="l29"/><axis xyz="0 0 1"/></joint>
<joint name="j30" type="continuous"><parent link="l29"/><child link="l30"/><axis xyz="0 0 1"/></joint>
<joint name="j31" type="continuous"><parent link="l30"/><child link="l31"/><axis xyz="0 0 1"/></joint>
<joint name="j32" type="continuous"><parent link="l31"/><child link="l32"/><axis xyz="0 0 1"/></joint>
<joint name="j33" type="continuous"><parent link="l32"/><child link="l33"/><axis xyz="0 0 1"/></joint>
<joint name="j34" type="continuous"><parent link="l33"/><child link="l34"/><axis xyz="0 0 1"/></joint>
<joint name="j35" type="continuous"><parent link="l34"/><child link="l35"/><axis xyz="0 0 1"/></joint>
<joint name="j36" type="continuous"><parent link="l35"/><child link="l36"/><axis xyz="0 0 1"/></joint>
<joint name="j37" type="continuous"><parent link="l36"/><child link="l37"/><axis xyz="0 0 1"/></joint>
<joint name="j38" type="continuous"><parent link="l37"/><child link="l38"/><axis xyz="0 0 1"/></joint>
<joint name="j39" type="continuous"><parent link="l38"/><child link="l39"/><axis xyz="0 0 1"/></joint>
<joint name="j40" type="continuous"><parent link="l39"/><child link="l40"/><axis xyz="0 0 1"/></joint>
<joint name="j41" type="continuous"><parent link="l40"/><child link="l41"/><axis xyz="0 0 1"/></joint>
<joint name="j42" type="continuous"><parent link="l41"/><child link="l42"/><axis xyz="0 0 1"/></joint>
<joint name="j43" type="continuous"><parent link="l42"/><child link="l43"/><axis xyz="0 0 1"/></joint>
<joint name="j44" type="continuous"><parent link="l43"/><child link="l44"/><axis xyz="0 0 1"/></joint>
<joint name="j45" type="continuous"><parent link="l44"/><child link="l45"/><axis xyz="0 0 1"/></joint>
<joint name="j46" type="continuous"><parent link="l45"/><child link="l46"/><axis xyz="0 0 1"/></joint>
<joint name="j47" type="continuous"><parent link="l46"/><child link="l47"/><axis xyz="0 0 1"/></joint>
<joint name="j48" type="continuous"><parent link="l47"/><child link="l48"/><axis xyz="0 0 1"/></joint>
<joint name="j49" type="continuous"><parent link="l48"/><child link="l49"/><axis xyz="0 0 1"/></joint>
<joint name="j50" type="continuous"><parent link="l49"/><child link="l50"/><axis xyz="0 0 1"/></joint>
<joint name="j51" type="continuous"><parent link="l50"/><child link="l51"/><axis xyz="0 0 1"/></joint>
<joint name="j52" type="continuous"><parent link="l51"/><child link="l52"/><axis xyz="0 0 1"/></joint>
<joint name="j53" type="continuous"><parent link="l52"/><child link="l53"/><axis xyz="0 0 1"/></joint>
<joint name="j54" type="continuous"><parent link="l53"/><child link="l54"/><axis xyz="0 0 1"/></joint>
<joint name="j55" type="continuous"><parent link="l54"/><child link="l55"/><axis xyz="0 0 1"/></joint>
<joint name="j56" type="continuous"><parent link="l55"/><child link="l56"/><axis xyz="0 0 1"/></joint>
<joint name="j57" type="continuous"><parent link="l56"/><child link="l57"/><axis xyz="0 0 1"/></joint>
<joint name="j58" type="continuous"><parent link="l57"/><child link="l58"/><axis xyz="0 0 1"/></joint>
<joint name="j59" type="continuous"><parent link="l58"/><child link="l59"/><axis xyz="0 0 1"/></joint>
<joint name="j60" type="continuous"><parent link="l59"/><child link="l60"/><axis xyz="0 0 1"/></joint>
<joint name="j61" type="continuous"><parent link="l60"/><child link="l61"/><axis xyz="0 0 1"/></joint>
<joint name="j62" type="continuous"><parent link="l61"/><child link="l62"/><axis xyz="0 0 1"/></joint>
<joint name="j63" type="continuous"><parent link="l62"/><child link="l63"/><axis xyz="0 0 1"/></joint>
<joint name="j64" type="continuous"><parent link="l63"/><child link="l64"/><axis xyz="0 0 1"/></joint>
<joint name="j65" type="continuous"><parent link="l64"/><child link="l65"/><axis xyz="0 0 1"/></joint>
<joint name="j66" type="continuous"><parent link="l65"/><child link="l66"/><axis xyz="0 0 1"/></joint>
<joint name="j67" type="continuous"><parent link="l66"/><child link="l67"/><axis xyz="0 0 1"/></joint>
<joint name="j68" type="continuous"><parent link="l67"/><child link="l68"/><axis xyz="0 0 1"/></joint>
<joint name="j69" type="continuous"><parent link="l68"/><child link="l69"/><axis xyz="0 0 1"/></joint>
<joint name="j70" type="continuous"><parent link="l69"/><child link="l70"/><axis xyz="0 0 1"/></joint>
<joint name="j71" type="continuous"><parent link="l70"/><child link="l71"/><axis xyz="0 0 1"/></joint>
<joint name="j72" type="continuous"><parent link="l71"/><child link="l72"/><axis xyz="0 0 1"/></joint>
<joint name="j73" type="continuous"><parent link="l72"/><child link="l73"/><axis xyz="0 0 1"/></joint>
<joint name="j74" type="continuous"><parent link="l73"/><child link="l74"/><axis xyz="0 0 1"/></joint>
<joint name="j75" type="continuous"><parent link="l74"/><child link="l75"/><axis xyz="0 0 1"/></joint>
<joint name="j76" type="continuous"><parent link="l75"/><child link="l76"/><axis xyz="0 0 1"/></joint>
<joint name="j77" type="continuous"><parent link="l76"/><child link="l77"/><axis xyz="0 0 1"/></joint>
<joint name="j78" type="continuous"><parent link="l77"/><child link="l78"/><axis xyz="0 0 1"/></joint>
<joint name="j79" type="continuous"><parent link="l78"/><child link="l79"/><axis xyz="0 0 1"/></joint>
<joint name="j80" type="continuous"><parent link="l79"/><child link="l80"/><axis xyz="0 0 1"/></joint>
<joint name="j81" type="continuous"><parent link="l80"/><child link="l81"/><axis xyz="0 0 1"/></joint>
<joint name="j82" type="continuous"><parent link="l81"/><child link="l82"/><axis xyz="0 0 1"/></joint>
<joint name="j83" type="continuous"><parent link="l82"/><child link="l83"/><axis xyz="0 0 1"/></joint>
<joint name="j84" type="continuous"><parent link="l83"/><child link="l84"/><axis xyz="0 0 1"/></joint>
<joint name="j85" type="continuous"><parent link="l84"/><child link="l85"/><axis xyz="0 0 1"/></joint>
<joint name="j86" type="continuous"><parent link="l85"/><child link="l86"/><axis xyz="0 0 1"/></joint>
<joint name="j87" type="continuous"><parent link="l86"/><child link="l87"/><axis xyz="0 0 1"/></joint>
<joint name="j88" type="continuous"><parent link="l87"/><child link="l88"/><axis xyz="0 0 1"/></joint>
<joint name="j89" type="continuous"><parent link="l88"/><child link="l89"/><axis xyz="0 0 1"/></joint>
<joint name="j90" type="continuous"><parent link="l89"/><child link="l90"/><axis xyz="0 0 1"/></joint>
<joint name="j91" type="continuous"><parent link="l90"/><child link="l91"/><axis xyz="0 0 1"/></joint>
<joint name="j92" type="continuous"><parent link="l91"/><child link="l92"/><axis xyz="0 0 1"/></joint>
<joint name="j93" type="continuous"><parent link="l92"/><child link="l93"/><axis xyz="0 0 1"/></joint>
<joint name="j94" type="continuous"><parent link="l93"/><child link="l94"/><axis xyz="0 0 1"/></joint>
<joint name="j95" type="continuous"><parent link="l94"/><child link="l95"/><axis xyz="0 0 1"/></joint>
<joint name="j96" type="continuous"><parent link="l95"/><child link="l96"/><axis xyz="0 0 1"/></joint>
<joint name="j97" type="continuous"><parent link="l96"/><child link="l97"/><axis xyz="0 0 1"/></joint>
<joint name="j98" type="continuous"><parent link="l97"/><child link="l98"/><axis xyz="0 0 1"/></joint>
<joint name="j99" type="continuous"><parent link="l98"/><child link="l99"/><axis xyz="0 0 1"/></joint>
</robot>
