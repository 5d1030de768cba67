<!-- Scooting with both wheels on a large board (paper Sec. VI-B): a free 1.20 x 0.70 x 0.03 m,
     4 kg board on flat ground, centred under the robot standing at the origin (place it from
     code: qpos of joint object_root). Long enough for the wheels' travel on it in fast cycles
     (up to 0.6 m either way), wide enough for the 0.39 m wheel track with 0.13 m to spare.
     Friction per contact pair (paper Table I): wheel/ground 0.8, wheel/object 1.0,
     object/ground 0.3; change it through mjModel::pair_friction of the named pairs. -->
<mujoco model="tron1_scooting_board">
  <include file="tron1.xml"/>
  <visual>
    <headlight ambient="0.4 0.4 0.4" diffuse="0.6 0.6 0.6"/>
  </visual>
  <worldbody>
    <light name="sun" pos="0 0 4" dir="0 0 -1" directional="true"/>
    <geom name="floor" type="plane" class="env" size="20 20 0.1" rgba="0.6 0.65 0.7 1"/>
    <!-- uniform-box inertia m (b^2 + c^2) / 12 etc. -->
    <body name="object" pos="0 0 0.015">
      <freejoint name="object_root"/>
      <inertial pos="0 0 0" mass="4" diaginertia="0.1636333333 0.4803 0.6433333333"/>
      <geom name="object" type="box" size="0.6 0.35 0.015" contype="4" conaffinity="1"
            rgba="0.85 0.55 0.2 1"/>
    </body>
  </worldbody>
  <contact>
    <pair name="wheel_L_ground" geom1="wheel_L_collision" geom2="floor" condim="3"
          friction="0.8 0.8 0.005 0.0001 0.0001"/>
    <pair name="wheel_R_ground" geom1="wheel_R_collision" geom2="floor" condim="3"
          friction="0.8 0.8 0.005 0.0001 0.0001"/>
    <pair name="wheel_L_object" geom1="wheel_L_collision" geom2="object" condim="3"
          friction="1.0 1.0 0.005 0.0001 0.0001"/>
    <pair name="wheel_R_object" geom1="wheel_R_collision" geom2="object" condim="3"
          friction="1.0 1.0 0.005 0.0001 0.0001"/>
    <pair name="object_ground" geom1="object" geom2="floor" condim="3"
          friction="0.3 0.3 0.005 0.0001 0.0001"/>
  </contact>
</mujoco>
