<?xml version="1.0"?>
<!-- Rocky 8, the JPL research rover coresim simulates coring rock: the same rover as
     assets/rovers/rocky8.ron (and the parametric family's default, `rover: (wheels: 6)`), as URDF.

     A six-wheel rocker-bogie: a rocker each side on the chassis, coupled by the differential (the right
     rocker mimics the left with multiplier -1), a bogie at each rocker's rear carrying the middle and
     rear wheels; a 5-DOF arm (yaw, three pitches, roll) at the front left of the chassis top and the
     coring tool fixed on the roll flange. Every frame is parallel to the rover's at zero joint angles
     (x forward, y left, z up); the chassis origin is its centre of mass, 0.32 m above the ground.

     Each link's inertial is its rocky8.ron body's mass parts (boxes, cylinders, point masses) combined
     about their centre of mass. The chassis mass is scaled by the scenario's total_mass_kg (62 kg).
     What URDF cannot say, the scenario does (rover: Urdf(..)): which links are wheels (each needs its
     collision cylinder: radius, width and axle), the arm's base link and the tool link (its collision
     cylinder runs from the mount to the tip). Joint limits here are coresim's defaults for the
     documentation of the file: coresim takes the stops and rates from the scenario's `limits`.
     Masses: kg; lengths: m; inertias: kg m^2; angles: rad. -->
<robot name="Rocky 8">
  <link name="chassis">
    <inertial>
      <origin xyz="0 0 0"/>
      <mass value="42.6"/>
      <inertia ixx="0.6478750000000001" ixy="0" ixz="0" iyy="1.3578750000000002" iyz="0" izz="1.8460000000000003"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0"/>
      <geometry><box size="0.6 0.4 0.15"/></geometry>
    </visual>
    <visual>
      <origin xyz="-0.15 0 0.3"/>
      <geometry><cylinder radius="0.018" length="0.45"/></geometry>
    </visual>
    <visual>
      <origin xyz="-0.15 0 0.555"/>
      <geometry><box size="0.08 0.2 0.07"/></geometry>
    </visual>
  </link>
  <link name="rocker_l">
    <inertial>
      <origin xyz="0.06333333333333334 0.028833333333333332 -0.07333333333333333"/>
      <mass value="1.5"/>
      <inertia ixx="0.008127416666666661" ixy="-0.01369583333333333" ixz="0.01488333333333333" iyy="0.08986666666666666" iyz="0.003315833333333333" izz="0.08672741666666667"/>
    </inertial>
    <visual>
      <origin xyz="0.19 0.04325 -0.075" rpy="0 1.9382102301674125 0.22381780101365917"/>
      <geometry><cylinder radius="0.015" length="0.41759100804495297"/></geometry>
    </visual>
    <visual>
      <origin xyz="-0.095 0 -0.035" rpy="0 1.923786714621807 3.141592653589793"/>
      <geometry><cylinder radius="0.015" length="0.2024845673131659"/></geometry>
    </visual>
  </link>
  <link name="rocker_r">
    <inertial>
      <origin xyz="0.06333333333333334 -0.028833333333333332 -0.07333333333333333"/>
      <mass value="1.5"/>
      <inertia ixx="0.008127416666666661" ixy="0.01369583333333333" ixz="0.01488333333333333" iyy="0.08986666666666666" iyz="-0.003315833333333333" izz="0.08672741666666667"/>
    </inertial>
    <visual>
      <origin xyz="0.19 -0.04325 -0.075" rpy="0 1.9382102301674125 -0.22381780101365917"/>
      <geometry><cylinder radius="0.015" length="0.41759100804495297"/></geometry>
    </visual>
    <visual>
      <origin xyz="-0.095 0 -0.035" rpy="0 1.923786714621807 3.141592653589793"/>
      <geometry><cylinder radius="0.015" length="0.2024845673131659"/></geometry>
    </visual>
  </link>
  <link name="bogie_l">
    <inertial>
      <origin xyz="0 0.05766666666666666 -0.05333333333333333"/>
      <mass value="1"/>
      <inertia ixx="0.0030849444444444444" ixy="0" ixz="0" iyy="0.025488888888888887" iyz="0.0015377777777777777" izz="0.025729388888888885"/>
    </inertial>
    <visual>
      <origin xyz="0.095 0.04325 -0.04" rpy="0 1.936744020910324 0.4272221412232871"/>
      <geometry><cylinder radius="0.013" length="0.22356710402024715"/></geometry>
    </visual>
    <visual>
      <origin xyz="-0.095 0.04325 -0.04" rpy="0 1.936744020910324 2.7143705123665063"/>
      <geometry><cylinder radius="0.013" length="0.22356710402024715"/></geometry>
    </visual>
  </link>
  <link name="bogie_r">
    <inertial>
      <origin xyz="0 -0.05766666666666666 -0.05333333333333333"/>
      <mass value="1"/>
      <inertia ixx="0.0030849444444444444" ixy="0" ixz="0" iyy="0.025488888888888887" iyz="-0.0015377777777777777" izz="0.025729388888888885"/>
    </inertial>
    <visual>
      <origin xyz="0.095 -0.04325 -0.04" rpy="0 1.936744020910324 -0.4272221412232871"/>
      <geometry><cylinder radius="0.013" length="0.22356710402024715"/></geometry>
    </visual>
    <visual>
      <origin xyz="-0.095 -0.04325 -0.04" rpy="0 1.936744020910324 -2.7143705123665063"/>
      <geometry><cylinder radius="0.013" length="0.22356710402024715"/></geometry>
    </visual>
  </link>
  <link name="wheel_lf">
    <inertial>
      <origin xyz="0 0 0"/>
      <mass value="1.5"/>
      <inertia ixx="0.005641125" ixy="0" ixz="0" iyy="0.0075000000000000015" iyz="0" izz="0.005641125"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="-1.5707963267948966 0 0"/>
      <geometry><cylinder radius="0.1" length="0.123"/></geometry>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="-1.5707963267948966 0 0"/>
      <geometry><cylinder radius="0.1" length="0.123"/></geometry>
    </collision>
  </link>
  <link name="wheel_lm">
    <inertial>
      <origin xyz="0 0 0"/>
      <mass value="1.5"/>
      <inertia ixx="0.005641125" ixy="0" ixz="0" iyy="0.0075000000000000015" iyz="0" izz="0.005641125"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="-1.5707963267948966 0 0"/>
      <geometry><cylinder radius="0.1" length="0.123"/></geometry>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="-1.5707963267948966 0 0"/>
      <geometry><cylinder radius="0.1" length="0.123"/></geometry>
    </collision>
  </link>
  <link name="wheel_lr">
    <inertial>
      <origin xyz="0 0 0"/>
      <mass value="1.5"/>
      <inertia ixx="0.005641125" ixy="0" ixz="0" iyy="0.0075000000000000015" iyz="0" izz="0.005641125"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="-1.5707963267948966 0 0"/>
      <geometry><cylinder radius="0.1" length="0.123"/></geometry>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="-1.5707963267948966 0 0"/>
      <geometry><cylinder radius="0.1" length="0.123"/></geometry>
    </collision>
  </link>
  <link name="wheel_rf">
    <inertial>
      <origin xyz="0 0 0"/>
      <mass value="1.5"/>
      <inertia ixx="0.005641125" ixy="0" ixz="0" iyy="0.0075000000000000015" iyz="0" izz="0.005641125"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="-1.5707963267948966 0 0"/>
      <geometry><cylinder radius="0.1" length="0.123"/></geometry>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="-1.5707963267948966 0 0"/>
      <geometry><cylinder radius="0.1" length="0.123"/></geometry>
    </collision>
  </link>
  <link name="wheel_rm">
    <inertial>
      <origin xyz="0 0 0"/>
      <mass value="1.5"/>
      <inertia ixx="0.005641125" ixy="0" ixz="0" iyy="0.0075000000000000015" iyz="0" izz="0.005641125"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="-1.5707963267948966 0 0"/>
      <geometry><cylinder radius="0.1" length="0.123"/></geometry>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="-1.5707963267948966 0 0"/>
      <geometry><cylinder radius="0.1" length="0.123"/></geometry>
    </collision>
  </link>
  <link name="wheel_rr">
    <inertial>
      <origin xyz="0 0 0"/>
      <mass value="1.5"/>
      <inertia ixx="0.005641125" ixy="0" ixz="0" iyy="0.0075000000000000015" iyz="0" izz="0.005641125"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="-1.5707963267948966 0 0"/>
      <geometry><cylinder radius="0.1" length="0.123"/></geometry>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="-1.5707963267948966 0 0"/>
      <geometry><cylinder radius="0.1" length="0.123"/></geometry>
    </collision>
  </link>
  <link name="arm_yaw">
    <inertial>
      <origin xyz="0 0 0.04"/>
      <mass value="0.8"/>
      <inertia ixx="0.0008316666666666668" ixy="0" ixz="0" iyy="0.0008316666666666668" iyz="0" izz="0.00081"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.04"/>
      <geometry><cylinder radius="0.045" length="0.08"/></geometry>
    </visual>
    <collision>
      <origin xyz="0 0 0.04"/>
      <geometry><cylinder radius="0.045" length="0.08"/></geometry>
    </collision>
  </link>
  <link name="arm_shoulder">
    <inertial>
      <origin xyz="0.15 0 0"/>
      <mass value="1.2"/>
      <inertia ixx="0.0005399999999999999" ixy="0" ixz="0" iyy="0.009269999999999999" iyz="0" izz="0.009269999999999999"/>
    </inertial>
    <visual>
      <origin xyz="0.15 0 0" rpy="0 1.5707963267948966 0"/>
      <geometry><cylinder radius="0.03" length="0.3"/></geometry>
    </visual>
    <collision>
      <origin xyz="0.15 0 0" rpy="0 1.5707963267948966 0"/>
      <geometry><cylinder radius="0.03" length="0.3"/></geometry>
    </collision>
  </link>
  <link name="arm_elbow">
    <inertial>
      <origin xyz="0.15 0 0"/>
      <mass value="1"/>
      <inertia ixx="0.00039200000000000004" ixy="0" ixz="0" iyy="0.007696000000000001" iyz="0" izz="0.007696000000000001"/>
    </inertial>
    <visual>
      <origin xyz="0.15 0 0" rpy="0 1.5707963267948966 0"/>
      <geometry><cylinder radius="0.028" length="0.3"/></geometry>
    </visual>
    <collision>
      <origin xyz="0.15 0 0" rpy="0 1.5707963267948966 0"/>
      <geometry><cylinder radius="0.028" length="0.3"/></geometry>
    </collision>
  </link>
  <link name="arm_wrist">
    <inertial>
      <origin xyz="0.04 0 0"/>
      <mass value="0.5"/>
      <inertia ixx="0.000225" ixy="0" ixz="0" iyy="0.0003791666666666667" iyz="0" izz="0.0003791666666666667"/>
    </inertial>
    <visual>
      <origin xyz="0.04 0 0" rpy="0 1.5707963267948966 0"/>
      <geometry><cylinder radius="0.03" length="0.08"/></geometry>
    </visual>
    <collision>
      <origin xyz="0.04 0 0" rpy="0 1.5707963267948966 0"/>
      <geometry><cylinder radius="0.03" length="0.08"/></geometry>
    </collision>
  </link>
  <link name="arm_roll">
    <inertial>
      <origin xyz="0.03 0 0"/>
      <mass value="0.4"/>
      <inertia ixx="0.00024500000000000005" ixy="0" ixz="0" iyy="0.0002425" iyz="0" izz="0.0002425"/>
    </inertial>
    <visual>
      <origin xyz="0.03 0 0" rpy="0 1.5707963267948966 0"/>
      <geometry><cylinder radius="0.035" length="0.06"/></geometry>
    </visual>
    <collision>
      <origin xyz="0.03 0 0" rpy="0 1.5707963267948966 0"/>
      <geometry><cylinder radius="0.035" length="0.06"/></geometry>
    </collision>
  </link>
  <link name="tool">
    <inertial>
      <origin xyz="0.125 0 0"/>
      <mass value="1.5"/>
      <inertia ixx="0.0012" ixy="0" ixz="0" iyy="0.0084125" iyz="0" izz="0.0084125"/>
    </inertial>
    <visual>
      <origin xyz="0.125 0 0" rpy="0 1.5707963267948966 0"/>
      <geometry><cylinder radius="0.04" length="0.25"/></geometry>
    </visual>
    <collision>
      <origin xyz="0.125 0 0" rpy="0 1.5707963267948966 0"/>
      <geometry><cylinder radius="0.04" length="0.25"/></geometry>
    </collision>
  </link>
  <!-- The suspension: passive joints (effort 0; velocity is nominal, they have no rate limit). -->
  <joint name="differential" type="revolute">
    <parent link="chassis"/>
    <child link="rocker_l"/>
    <origin xyz="0 0.2435 -0.07"/>
    <axis xyz="0 1 0"/>
    <limit lower="-0.4363323129985824" upper="0.4363323129985824" effort="0" velocity="100"/>
  </joint>
  <!-- The differential: the right rocker turns opposite to the left. -->
  <joint name="rocker_r" type="revolute">
    <parent link="chassis"/>
    <child link="rocker_r"/>
    <origin xyz="0 -0.2435 -0.07"/>
    <axis xyz="0 1 0"/>
    <limit lower="-0.4363323129985824" upper="0.4363323129985824" effort="0" velocity="100"/>
    <mimic joint="differential" multiplier="-1"/>
  </joint>
  <joint name="bogie_l" type="revolute">
    <parent link="rocker_l"/>
    <child link="bogie_l"/>
    <origin xyz="-0.19 0 -0.07"/>
    <axis xyz="0 1 0"/>
    <limit lower="-0.6108652381980153" upper="0.6108652381980153" effort="0" velocity="100"/>
  </joint>
  <joint name="bogie_r" type="revolute">
    <parent link="rocker_r"/>
    <child link="bogie_r"/>
    <origin xyz="-0.19 0 -0.07"/>
    <axis xyz="0 1 0"/>
    <limit lower="-0.6108652381980153" upper="0.6108652381980153" effort="0" velocity="100"/>
  </joint>
  <!-- The wheels turn on their axles; coresim brakes them while coring. -->
  <joint name="wheel_lf" type="continuous">
    <parent link="rocker_l"/>
    <child link="wheel_lf"/>
    <origin xyz="0.38 0.0865 -0.15"/>
    <axis xyz="0 1 0"/>
  </joint>
  <joint name="wheel_lm" type="continuous">
    <parent link="bogie_l"/>
    <child link="wheel_lm"/>
    <origin xyz="0.19 0.0865 -0.08"/>
    <axis xyz="0 1 0"/>
  </joint>
  <joint name="wheel_lr" type="continuous">
    <parent link="bogie_l"/>
    <child link="wheel_lr"/>
    <origin xyz="-0.19 0.0865 -0.08"/>
    <axis xyz="0 1 0"/>
  </joint>
  <joint name="wheel_rf" type="continuous">
    <parent link="rocker_r"/>
    <child link="wheel_rf"/>
    <origin xyz="0.38 -0.0865 -0.15"/>
    <axis xyz="0 1 0"/>
  </joint>
  <joint name="wheel_rm" type="continuous">
    <parent link="bogie_r"/>
    <child link="wheel_rm"/>
    <origin xyz="0.19 -0.0865 -0.08"/>
    <axis xyz="0 1 0"/>
  </joint>
  <joint name="wheel_rr" type="continuous">
    <parent link="bogie_r"/>
    <child link="wheel_rr"/>
    <origin xyz="-0.19 -0.0865 -0.08"/>
    <axis xyz="0 1 0"/>
  </joint>
  <!-- The arm: yaw, shoulder, elbow and wrist pitches, roll about the tool axis. -->
  <joint name="joint1" type="revolute">
    <parent link="chassis"/>
    <child link="arm_yaw"/>
    <origin xyz="0.26 0.14 0.075"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3.3161255787892263" upper="3.3161255787892263" effort="80" velocity="1.5"/>
  </joint>
  <joint name="joint2" type="revolute">
    <parent link="arm_yaw"/>
    <child link="arm_shoulder"/>
    <origin xyz="0 0 0.08"/>
    <axis xyz="0 1 0"/>
    <limit lower="-1.7453292519943295" upper="1.7453292519943295" effort="160" velocity="1.5"/>
  </joint>
  <joint name="joint3" type="revolute">
    <parent link="arm_shoulder"/>
    <child link="arm_elbow"/>
    <origin xyz="0.3 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.792526803190927" upper="2.792526803190927" effort="110" velocity="1.5"/>
  </joint>
  <joint name="joint4" type="revolute">
    <parent link="arm_elbow"/>
    <child link="arm_wrist"/>
    <origin xyz="0.3 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.0943951023931953" upper="2.0943951023931953" effort="60" velocity="2"/>
  </joint>
  <joint name="joint5" type="revolute">
    <parent link="arm_wrist"/>
    <child link="arm_roll"/>
    <origin xyz="0.08 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-17.453292519943297" upper="17.453292519943297" effort="30" velocity="10"/>
  </joint>
  <!-- The coring tool on the roll flange: its cylinder runs from the mount (the force-torque sensor) to the bit's tip. -->
  <joint name="tool_flange" type="fixed">
    <parent link="arm_roll"/>
    <child link="tool"/>
    <origin xyz="0.06 0 0"/>
  </joint>
</robot>
