<?xml version="1.0" encoding="UTF-8"?>
<!--
  Spread any cloth the robot sees (beyond the paper, trees/spread_cloth.xml): the paper's
  deformation controller, with the grasp point chosen anywhere on the perceived cloth,
  pull-to-reach and folded corners laid back first.

  Each round: fold the arm out of the camera's view and look (SurveyCloth). Done when every
  feature is within tolerance. Else, if a feature is hidden under a folded-over corner,
  one pass at the fold: grasp the flap and lay it back over the fold line (or, if the flap
  lies beyond reach, drag the cloth under it nearer first). Else grasp where a drag is
  predicted to bring the lagging features home fastest (any reachable cloth point, from the
  standing pose that serves it best: the one the robot stands at if it serves), and
  regulate the features that follow that grasp with the deformation controller, starting
  its Jacobian from the follow model's prediction. ChooseGrasp fails, once, with the reason,
  when nothing more can be done; the tree then ends in FAILURE.
-->
<root BTCPP_format="4" main_tree_to_execute="SpreadAnyCloth">
  <BehaviorTree ID="SpreadAnyCloth">
    <Sequence>
      <InitializeWholeRobotSystem/>
      <ForceSuccess>
        <KeepRunningUntilFailure name="UntilSpreadOrStuck">
          <Sequence name="OneRound">
            <SurveyCloth/>
            <Inverter>
              <IsClothFlattened margin="0.003"/>
            </Inverter>
            <Fallback>
              <Sequence name="LayBackAFold">
                <FindFoldedCorner standing_pose="{stand}" grasp_point="{grasp}"
                                  place_point="{place}" lift="{lift}"
                                  max_cloth_motion="{still}"/>
                <ForceSuccess>
                  <Sequence>
                    <SubTree ID="GraspFrom" stand="{stand}" grasp="{grasp}" check="-1"
                             ratio="0.0" contact="true"/>
                    <CarryGraspedPoint place_point="{place}" lift="{lift}"
                                       max_cloth_motion="{still}"/>
                  </Sequence>
                </ForceSuccess>
              </Sequence>
              <Sequence name="SpreadWhereItLags">
                <ChooseGrasp standing_pose="{stand}" grasp_point="{grasp}"
                             check_feature="{check}" follow_ratio="{ratio}"
                             by_contact="{contact}" controlled_features="{controlled}"
                             prior="{prior}"/>
                <ForceSuccess>
                  <Sequence>
                    <SubTree ID="GraspFrom" stand="{stand}" grasp="{grasp}" check="{check}"
                             ratio="{ratio}" contact="{contact}"/>
                    <DeformationControl features="{controlled}" prior="{prior}"
                                        tolerance="0.012" stop_when_spread="true"
                                        reach_limit="true" cbf="true" timeout="60"/>
                  </Sequence>
                </ForceSuccess>
              </Sequence>
            </Fallback>
            <ReleaseCloth/>
          </Sequence>
        </KeepRunningUntilFailure>
      </ForceSuccess>
      <ReleaseCloth/>
      <StopRobot/>
      <IsClothFlattened margin="0.003"/>
    </Sequence>
  </BehaviorTree>

  <BehaviorTree ID="GraspFrom">
    <Sequence>
      <WalkToStandingPose standing_pose="{stand}"/>
      <RetryUntilSuccessful num_attempts="3">
        <MoveEndEffectorAndCheck grasp_point="{grasp}" feature_id="{check}" grasp_offset="0"
                                 follow_ratio="{ratio}" by_contact="{contact}" speed="0.12"/>
      </RetryUntilSuccessful>
    </Sequence>
  </BehaviorTree>

  <TreeNodesModel>
    <SubTree ID="GraspFrom">
      <input_port name="stand" type="std::vector&lt;double&gt;">x;y;yaw (m, m, rad) to stand at</input_port>
      <input_port name="grasp" type="std::vector&lt;double&gt;">x;y;z (m, world) to grasp at</input_port>
      <input_port name="check" type="int">the feature that must follow the grasp (-1: contact)</input_port>
      <input_port name="ratio" type="double">how far it must follow the gripper</input_port>
      <input_port name="contact" type="bool">check the grasp by contact sensing alone</input_port>
    </SubTree>
  </TreeNodesModel>
</root>
