<!-- Tron1 on flat ground with two traffic cones to weave around (pedipulation's velocity-tracking
     run). The cones are markers only (no contacts); examples/velocity_tracking places them on the
     commanded path through mjModel::geom_pos. Friction per contact pair (paper Table I):
     wheel/ground 0.8. -->
<mujoco model="tron1_cones">
  <include file="tron1.xml"/>
  <visual>
    <headlight ambient="0.4 0.4 0.4" diffuse="0.6 0.6 0.6"/>
  </visual>
  <worldbody>
    <light name="sun" pos="0 0 4" dir="0 0 -1" directional="true"/>
    <geom name="floor" type="plane" class="env" size="20 20 0.1" rgba="0.6 0.65 0.7 1"/>
    <geom name="cone_1" type="cylinder" size="0.08 0.2" pos="1.6 0.3 0.2" contype="0" conaffinity="0" rgba="1 0.45 0 1"/>
    <geom name="cone_2" type="cylinder" size="0.08 0.2" pos="3.2 0.3 0.2" contype="0" conaffinity="0" rgba="1 0.45 0 1"/>
  </worldbody>
  <contact>
    <pair name="wheel_L_ground" geom1="wheel_L_collision" geom2="floor" condim="3"
          friction="0.8 0.8 0.005 0.0001 0.0001"/>
    <pair name="wheel_R_ground" geom1="wheel_R_collision" geom2="floor" condim="3"
          friction="0.8 0.8 0.005 0.0001 0.0001"/>
  </contact>
</mujoco>
