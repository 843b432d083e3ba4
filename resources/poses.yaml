# Named joint poses of the thesis (chapter 9), in degrees or radians as noted.
poses:
  P1: {q_rad: [0, 0, 0, 0, 0, 0, 0]}                                 # 9.3: least loaded, arm up
  P2: {q_rad: [0, 1.5707963267948966, 0, 0, 0, 0, 0]}                # 9.3: most loaded, arm out
  P3: {q_rad: [0, 0.3928, 0, -1.1781, 0, 1.5709, 0]}                 # 9.4: working point
  P4: {q_rad: [0, 0.3928, 0, -1.1781, 0, 1.5709, 0]}                 # 9.5: = P3
  P5: {q_rad: [0, 0.3928, 0, -1.1781, 0, 1.5709, -0.7853]}           # 9.6: brush on
