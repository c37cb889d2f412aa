# tablecloth: the simulated camera as a hardware camera file (recorded)
intrinsics:
  cx: 320.0
  cy: 239.0
  fx: 415.69219381653056
  fy: 415.69219381653056
plane_offset: 0.005
pose:
  position:
  - 0.0
  - 0.0
  - 2.31
  quaternion_xyzw:
  - 1.0
  - 0.0
  - 0.0
  - -0.0
rate_hz: 1.0
resolution:
- 640
- 480
source: frames
table_height: 0.28
