<!-- Retrieval (pedipulation): a small 1 kg flat object under a desk. The desk top spans
     z = 0.76 ... 0.79 m, inside the height band of the standing torso's collision box
     (~0.74 ... 0.93 m at q = 0), so the torso cannot go under it (nor over it), while the legs
     (abad/hip collision shapes top out at ~0.70 m) can reach under it to the object. Friction per contact pair (paper Table I):
     wheel/ground 0.8, wheel/object 1.0, object/ground 0.3 (mjModel::pair_friction of the named
     pairs). The desk collides with the robot's body and with the object through contype/
     conaffinity (desk 2/5); the wheels touch only the floor and the object. -->
<mujoco model="tron1_desk">
  <include file="tron1.xml"/>
  <visual>
    <headlight ambient="0.4 0.4 0.4" diffuse="0.6 0.6 0.6"/>
  </visual>
  <worldbody>
    <light name="sun" pos="0 0 4" dir="0 0 -1" directional="true"/>
    <geom name="floor" type="plane" class="env" size="20 20 0.1" rgba="0.6 0.65 0.7 1"/>
    <body name="desk" pos="1.1 0 0">
      <geom name="desk_top" type="box" class="env" conaffinity="5" size="0.4 0.6 0.015"
            pos="0 0 0.775" rgba="0.55 0.4 0.25 1"/>
      <geom name="desk_leg_fl" type="box" class="env" conaffinity="5" size="0.02 0.02 0.38"
            pos="0.37 0.57 0.38" rgba="0.55 0.4 0.25 1"/>
      <geom name="desk_leg_fr" type="box" class="env" conaffinity="5" size="0.02 0.02 0.38"
            pos="0.37 -0.57 0.38" rgba="0.55 0.4 0.25 1"/>
      <geom name="desk_leg_bl" type="box" class="env" conaffinity="5" size="0.02 0.02 0.38"
            pos="-0.37 0.57 0.38" rgba="0.55 0.4 0.25 1"/>
      <geom name="desk_leg_br" type="box" class="env" conaffinity="5" size="0.02 0.02 0.38"
            pos="-0.37 -0.57 0.38" rgba="0.55 0.4 0.25 1"/>
    </body>
    <!-- 0.25 x 0.25 x 0.02 m, 1 kg, under the desk top -->
    <body name="object" pos="1.0 0 0.01">
      <freejoint name="object_root"/>
      <inertial pos="0 0 0" mass="1" diaginertia="0.0052416667 0.0052416667 0.0104166667"/>
      <geom name="object" type="box" size="0.125 0.125 0.01" contype="4" conaffinity="1"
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
