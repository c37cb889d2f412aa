# generated_hard_5: the simulated camera as a hardware camera file (recorded)
intrinsics:
  cx: 320.0
  cy: 239.0
  fx: 415.69219381653056
  fy: 415.69219381653056
plane_offset: 0.005
pose:
  position:
  - -0.3819
  - 0.2647
  - 2.3218
  quaternion_xyzw:
  - 0.9949480547448772
  - -0.09967207374881792
  - 0.010325044649799007
  - -0.00610241976388378
rate_hz: 1.0
resolution:
- 640
- 480
source: frames
table_height: 0.25
