<!-- pedipulation's own Tron1 wheel-foot (WF_TRON1A) MuJoCo model, written by
     models/tron1/generate_models.py from docs/tron1.md (same numbers as tron1.urdf;
     joint defaults and sensors from its sec. 5 and 8). Robot only: include it from a
     scene_*.xml, which adds the ground, objects and the per-pair friction. MuJoCo 2.2.2.
     Collision classes (contype/conaffinity): robot 1/0 (no self-collision), wheels 0/0
     (they touch only through explicit <contact><pair>), environment 2/1. -->
<mujoco model="wheel_biped">
  <compiler angle="radian" inertiafromgeom="false" balanceinertia="false"/>
  <option timestep="0.001" gravity="0 0 -9.81" integrator="Euler"/>
  <default>
    <joint armature="0.01" damping="0.01"/>
    <geom condim="3" friction="0.6 0.005 0.0001" margin="0.001" contype="1" conaffinity="0" rgba="0.7 0.7 0.75 1"/>
    <default class="wheel">
      <joint frictionloss="0.01"/>
      <geom contype="0" conaffinity="0" rgba="0.15 0.15 0.15 1"/>
    </default>
    <default class="env">
      <geom contype="2" conaffinity="1" rgba="0.8 0.8 0.8 1"/>
    </default>
  </default>
  <worldbody>
    <body name="base_Link" pos="0 0 0.92">
      <freejoint name="root"/>
      <inertial pos="0.04576 0.00014 -0.16398" mass="9.585" quat="0.9724850941451988 -0.006218294809056934 -0.23284833928277182 0.003965522453189723" diaginertia="0.15443233885618865 0.11063925225468367 0.08462487888912767"/>
      <geom name="base_collision" type="box" size="0.135 0.13 0.095" pos="0.03 0 -0.072" quat="1.0 0 0 0"/>
      <body name="limx_imu" pos="0 0 0">
        <inertial pos="0 0 0" mass="0.01" quat="1.0 0 0 0" diaginertia="1e-06 1e-06 1e-06"/>
        <site name="imu" pos="0 0 0" size="0.01"/>
      </body>
      <body name="abad_L_Link" pos="0.05556 0.105 -0.2602">
        <joint name="abad_L_Joint" type="hinge" axis="1.0 0 0" range="-0.38397 1.39626" limited="true"/>
        <inertial pos="-0.06977 0.04479 0.00057" mass="1.469" quat="0.9809779588624848 -0.008187534505032418 -0.0070648753456353745 -0.19381768763730653" diaginertia="0.0013916268194898152 0.0025228855759337828 0.0020810416045763994"/>
        <geom name="abad_L_collision" type="cylinder" size="0.05 0.025" pos="0.03 0 0" quat="0.5003981633553667 0.49999984146591736 0.49960183664463337 0.49999984146591736"/>
        <body name="hip_L_Link" pos="-0.077 0.0205 0">
          <joint name="hip_L_Joint" type="hinge" axis="0 1.0 0" range="-1.012291 1.396263" limited="true"/>
          <inertial pos="-0.02869 -0.0477 -0.03992" mass="2.3" quat="0.90563592038557 -0.02411663223093447 0.2967727538766255 -0.30194022639208473" diaginertia="0.02302291090111815 0.023326358774693447 0.0027754803241884013"/>
          <geom name="hip_L_collision" type="cylinder" size="0.035 0.075" pos="-0.1 -0.03 -0.14" quat="0.9650925008813303 0 0.2619092681495244 0"/>
          <body name="knee_L_Link" pos="-0.15 -0.0205 -0.25981">
            <joint name="knee_L_Joint" type="hinge" axis="0 -1.0 0" range="-0.872665 1.361357" limited="true"/>
            <inertial pos="0.11913 0.01106 -0.20363" mass="1.49" quat="0.9663037510658793 0.029415912177759598 -0.25566365122392254 -0.005278468491357134" diaginertia="0.017185492290615768 0.01771066072683639 0.0010149969825478445"/>
            <geom name="knee_L_collision" type="cylinder" size="0.015 0.13" pos="0.078 0 -0.12" quat="0.962425197628238 0 -0.27154693695611287 0"/>
            <body name="wheel_L_Link" pos="0.15 0.0435 -0.25981" childclass="wheel">
              <joint name="wheel_L_Joint" type="hinge" axis="0 1.0 0" limited="false"/>
              <inertial pos="3e-05 0.00807 -2e-05" mass="1.08" quat="0.9659243379494116 -7.705701048403405e-07 0.2588245995932669 -1.3350605069535097e-06" diaginertia="0.005155680044601289 0.009742720000043607 0.005153439955355115"/>
              <geom name="wheel_L_collision" type="cylinder" size="0.127 0.025" pos="0 0.00707 0" quat="0.7071067811865476 0.7071067811865475 0 0"/>
              <site name="wheel_L_centre" pos="0 0 0" size="0.01"/>
            </body>
          </body>
        </body>
      </body>
      <body name="abad_R_Link" pos="0.05556 -0.105 -0.2602">
        <joint name="abad_R_Joint" type="hinge" axis="1.0 0 0" range="-1.39626 0.38397" limited="true"/>
        <inertial pos="-0.06977 -0.04479 0.00057" mass="1.469" quat="0.9809779588624848 0.008187534505032418 -0.0070648753456353745 0.19381768763730653" diaginertia="0.0013916268194898152 0.0025228855759337828 0.0020810416045763994"/>
        <geom name="abad_R_collision" type="cylinder" size="0.05 0.025" pos="0.03 0 0" quat="0.5003981633553667 0.49999984146591736 0.49960183664463337 0.49999984146591736"/>
        <body name="hip_R_Link" pos="-0.077 -0.0205 0">
          <joint name="hip_R_Joint" type="hinge" axis="0 -1.0 0" range="-1.396263 1.012291" limited="true"/>
          <inertial pos="-0.02869 0.0477 -0.03992" mass="2.3" quat="0.90563592038557 0.02411663223093447 0.2967727538766255 0.30194022639208473" diaginertia="0.02302291090111815 0.023326358774693447 0.0027754803241884013"/>
          <geom name="hip_R_collision" type="cylinder" size="0.035 0.075" pos="-0.1 0.03 -0.14" quat="0.9650925008813303 0 0.2619092681495244 0"/>
          <body name="knee_R_Link" pos="-0.15 0.0205 -0.25981">
            <joint name="knee_R_Joint" type="hinge" axis="0 1.0 0" range="-1.361357 0.872665" limited="true"/>
            <inertial pos="0.11913 -0.01106 -0.20363" mass="1.49" quat="0.9663037510658793 -0.029415912177759598 -0.25566365122392254 0.005278468491357134" diaginertia="0.017185492290615768 0.01771066072683639 0.0010149969825478445"/>
            <geom name="knee_R_collision" type="cylinder" size="0.015 0.13" pos="0.078 0 -0.12" quat="0.962425197628238 0 -0.27154693695611287 0"/>
            <body name="wheel_R_Link" pos="0.15 -0.0435 -0.25981" childclass="wheel">
              <joint name="wheel_R_Joint" type="hinge" axis="0 1.0 0" limited="false"/>
              <inertial pos="3e-05 -0.00807 -2e-05" mass="1.08" quat="0.9659243379494116 7.705701048403405e-07 0.2588245995932669 1.3350605069535097e-06" diaginertia="0.005155680044601289 0.009742720000043607 0.005153439955355115"/>
              <geom name="wheel_R_collision" type="cylinder" size="0.127 0.025" pos="0 -0.00707 0" quat="0.7071067811865476 0.7071067811865475 0 0"/>
              <site name="wheel_R_centre" pos="0 0 0" size="0.01"/>
            </body>
          </body>
        </body>
      </body>
    </body>
  </worldbody>
  <actuator>
    <motor name="abad_L_Motor" joint="abad_L_Joint" gear="1" ctrllimited="true" ctrlrange="-80 80"/>
    <motor name="hip_L_Motor" joint="hip_L_Joint" gear="1" ctrllimited="true" ctrlrange="-80 80"/>
    <motor name="knee_L_Motor" joint="knee_L_Joint" gear="1" ctrllimited="true" ctrlrange="-80 80"/>
    <motor name="wheel_L_Motor" joint="wheel_L_Joint" gear="1" ctrllimited="true" ctrlrange="-40 40"/>
    <motor name="abad_R_Motor" joint="abad_R_Joint" gear="1" ctrllimited="true" ctrlrange="-80 80"/>
    <motor name="hip_R_Motor" joint="hip_R_Joint" gear="1" ctrllimited="true" ctrlrange="-80 80"/>
    <motor name="knee_R_Motor" joint="knee_R_Joint" gear="1" ctrllimited="true" ctrlrange="-80 80"/>
    <motor name="wheel_R_Motor" joint="wheel_R_Joint" gear="1" ctrllimited="true" ctrlrange="-40 40"/>
  </actuator>
  <sensor>
    <framequat name="quat" objtype="site" objname="imu"/>
    <gyro name="gyro" site="imu"/>
    <accelerometer name="acc" site="imu"/>
  </sensor>
</mujoco>
