<?xml version="1.0"?>
<!-- posekit's own test robot: a base with a prismatic lift, a 6-axis arm and a two-finger
     gripper whose right finger mimics the left. Primitives only (box, cylinder, sphere), so it
     draws without meshes. Straight up the z axis at zero: the tool frame is at (0, 0, 1.39).
     Written for posekit; same licence as posekit. -->
<robot name="pk_arm">
  <material name="grey"><color rgba="0.6 0.6 0.6 1"/></material>
  <material name="orange"><color rgba="0.9 0.5 0.1 1"/></material>

  <link name="base">
    <visual>
      <origin xyz="0 0 0.025"/>
      <geometry><box size="0.3 0.3 0.05"/></geometry>
      <material name="grey"/>
    </visual>
  </link>

  <joint name="lift" type="prismatic">
    <parent link="base"/>
    <child link="column"/>
    <origin xyz="0 0 0.05"/>
    <axis xyz="0 0 1"/>
    <limit lower="0" upper="0.4" effort="500" velocity="0.2"/>
  </joint>
  <link name="column">
    <visual>
      <origin xyz="0 0 0.15"/>
      <geometry><cylinder radius="0.05" length="0.3"/></geometry>
      <material name="grey"/>
    </visual>
  </link>

  <joint name="shoulder_pan" type="revolute">
    <parent link="column"/>
    <child link="shoulder"/>
    <origin xyz="0 0 0.3"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3.1416" upper="3.1416" effort="100" velocity="2"/>
  </joint>
  <link name="shoulder">
    <visual>
      <geometry><sphere radius="0.06"/></geometry>
      <material name="orange"/>
    </visual>
  </link>

  <joint name="shoulder_lift" type="revolute">
    <parent link="shoulder"/>
    <child link="upper_arm"/>
    <origin xyz="0 0 0.06"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2" upper="2" effort="100" velocity="2"/>
  </joint>
  <link name="upper_arm">
    <visual>
      <origin xyz="0 0 0.2"/>
      <geometry><cylinder radius="0.04" length="0.4"/></geometry>
      <material name="orange"/>
    </visual>
  </link>

  <joint name="elbow" type="revolute">
    <parent link="upper_arm"/>
    <child link="forearm"/>
    <origin xyz="0 0 0.4"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.5" upper="2.5" effort="60" velocity="2"/>
  </joint>
  <link name="forearm">
    <visual>
      <origin xyz="0 0 0.175"/>
      <geometry><box size="0.06 0.06 0.35"/></geometry>
      <material name="orange"/>
    </visual>
  </link>

  <joint name="wrist_roll" type="revolute">
    <parent link="forearm"/>
    <child link="wrist"/>
    <origin xyz="0 0 0.35"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3.1416" upper="3.1416" effort="20" velocity="3"/>
  </joint>
  <link name="wrist">
    <visual>
      <geometry><sphere radius="0.04"/></geometry>
      <material name="grey"/>
    </visual>
  </link>

  <!-- The wrist pitch axis is the link's z, turned onto the arm's y by the roll of -90 deg. -->
  <joint name="wrist_pitch" type="revolute">
    <parent link="wrist"/>
    <child link="wrist_knuckle"/>
    <origin xyz="0 0 0.05" rpy="-1.5707963268 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2" upper="2" effort="20" velocity="3"/>
  </joint>
  <link name="wrist_knuckle">
    <visual>
      <geometry><cylinder radius="0.035" length="0.08"/></geometry>
      <material name="grey"/>
    </visual>
  </link>

  <!-- (0, -0.06, 0) in the knuckle frame is 0.06 further up the arm; the roll turns z back up. -->
  <joint name="tool_roll" type="continuous">
    <parent link="wrist_knuckle"/>
    <child link="flange"/>
    <origin xyz="0 -0.06 0" rpy="1.5707963268 0 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <link name="flange">
    <visual>
      <origin xyz="0 0 0.01"/>
      <geometry><cylinder radius="0.04" length="0.02"/></geometry>
      <material name="grey"/>
    </visual>
  </link>

  <joint name="hand_mount" type="fixed">
    <parent link="flange"/>
    <child link="hand"/>
    <origin xyz="0 0 0.02"/>
  </joint>
  <!-- Two visuals: the proxy is their bounds, x -0.03..0.03, y -0.07..0.07, z 0..0.04. -->
  <link name="hand">
    <visual>
      <origin xyz="0 0 0.02"/>
      <geometry><box size="0.04 0.14 0.04"/></geometry>
      <material name="grey"/>
    </visual>
    <visual>
      <origin xyz="0 0 0.01"/>
      <geometry><cylinder radius="0.03" length="0.02"/></geometry>
      <material name="orange"/>
    </visual>
  </link>

  <joint name="finger_left_joint" type="prismatic">
    <parent link="hand"/>
    <child link="finger_left"/>
    <origin xyz="0 0 0.04"/>
    <axis xyz="0 1 0"/>
    <limit lower="0" upper="0.04" effort="20" velocity="0.1"/>
  </joint>
  <link name="finger_left">
    <visual>
      <origin xyz="0 0.005 0.025"/>
      <geometry><box size="0.02 0.01 0.05"/></geometry>
      <material name="orange"/>
    </visual>
  </link>

  <joint name="finger_right_joint" type="prismatic">
    <parent link="hand"/>
    <child link="finger_right"/>
    <origin xyz="0 0 0.04"/>
    <axis xyz="0 -1 0"/>
    <limit lower="0" upper="0.04" effort="20" velocity="0.1"/>
    <mimic joint="finger_left_joint" multiplier="1" offset="0"/>
  </joint>
  <link name="finger_right">
    <visual>
      <origin xyz="0 -0.005 0.025"/>
      <geometry><box size="0.02 0.01 0.05"/></geometry>
      <material name="orange"/>
    </visual>
  </link>

  <joint name="tool_joint" type="fixed">
    <parent link="hand"/>
    <child link="tool0"/>
    <origin xyz="0 0 0.1"/>
  </joint>
  <link name="tool0"/>
</robot>
