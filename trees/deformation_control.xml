<?xml version="1.0" encoding="UTF-8"?>
<!--
  The paper's validation of model-free deformation control (Sec. V-B, Figs. 4-5): the base
  stays where it stands; the arm grasps the cloth at feature 3 and regulates all four
  features (y in R^8, K = 3.5 I) so that features 2 and 3 reach their targets while
  features 1 and 4 stay at theirs.
  If that grasp ends in a local minimum (the paper's assumption 3 rules such conditions
  out; condition 2 in simulation meets one), the robot lets go, grasps again at the
  reachable feature furthest from its target, and regulates once more, starting the
  Jacobian from a diminishing-rigidity prior: near the end the far features' errors
  are as large as the grasped one's, and the paper's identity prior would then drag
  the new grasp the wrong way.
  The gripper grasps at the marker itself (grasp_offset 0): the marker it hides is then
  the point it holds, so tracking it through the gripper's motion stays exact while the
  cloth turns about the grasp (the swing of condition 2 turns it by about 60 degrees).
-->
<root BTCPP_format="4" main_tree_to_execute="DeformationControlValidation">
  <BehaviorTree ID="DeformationControlValidation">
    <Sequence>
      <InitializeWholeRobotSystem/>
      <Script code="feature := 3"/>
      <LocateFeature feature_id="{feature}" grasp_point="{grasp}"/>
      <Fallback>
        <SubTree ID="GraspAndRegulate" feature="{feature}" grasp="{grasp}" rigidity="0.0"/>
        <Sequence name="RegraspWhereItLags">
          <SelectGraspFeature tolerance="0.005" feature_id="{feature}" grasp_point="{grasp}"/>
          <SubTree ID="GraspAndRegulate" feature="{feature}" grasp="{grasp}" rigidity="0.2"/>
        </Sequence>
      </Fallback>
      <ReleaseCloth/>
      <StopRobot/>
    </Sequence>
  </BehaviorTree>

  <BehaviorTree ID="GraspAndRegulate">
    <Sequence>
      <RetryUntilSuccessful num_attempts="5">
        <MoveEndEffectorAndCheck grasp_point="{grasp}" feature_id="{feature}" grasp_offset="0"/>
      </RetryUntilSuccessful>
      <DeformationControl features="1;2;3;4" tolerance="0.005" stacked_tolerance="0.03"
                          rigidity_length="{rigidity}" timeout="90"/>
    </Sequence>
  </BehaviorTree>

  <TreeNodesModel>
    <SubTree ID="GraspAndRegulate">
      <input_port name="feature" type="int">the feature to grasp</input_port>
      <input_port name="grasp" type="std::vector&lt;double&gt;">x;y;z (m, world) to grasp at</input_port>
      <input_port name="rigidity" type="double">m, the Jacobian prior's length (0: identity)</input_port>
    </SubTree>
  </TreeNodesModel>
</root>
