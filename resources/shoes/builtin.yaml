# The shoe a cleaning is planned for and the simulated cell builds (issue 14). Lengths in
# metres, in the shoe's frame: origin at the sole's centre on the stand, x towards the toe, z up.
# The built-in shoe of every program is this very file, compiled in.
shoe:
  name: builtin            # how the console and the results name this shoe
  # Where the plan expects the sole's centre in the robot base frame. rpy: roll about x, then
  # pitch about y, then yaw about z, in degrees (as the cell's shoe pose).
  # Turned 90° from the cell's default shoe (toe to +y): toe and heel then lie as far from the
  # robot as the sides, all within reach; toe-out along +x the toe's front is beyond the arm (the
  # wrist would be 0.82 m from the shoulder, which reaches 0.80 m) and the heel's back too close
  # (A4 would fold past its 120°). At x = 0.58 m, 4 cm nearer than the cell's default shoe, the far
  # side's strokes stay within reach with the 5.5 cm standoff the run seeks from.
  pose: {xyz_m: [0.58, 0.0, 0.20], rpy_deg: [0, 0, 90]}
  # Boxes and ellipsoids, axes along the shoe's: the simulated cell builds exactly these (as
  # geoms "shoe_" + name, so names are unique, letters, digits, _ and -), and the plan and its
  # coverage use the outer surface of their union. half_size_m: a box's half-extents or an
  # ellipsoid's semi-axes; centre_m: in the shoe frame; region: sole, toe, vamp, quarters or
  # heel, what the coverage is counted by (the sole is never brushed).
  primitives:
    - {name: sole, type: box, half_size_m: [0.14, 0.05, 0.012], centre_m: [0, 0, 0.012], region: sole}
    # The toe and the vamp are half-ellipsoids standing on the sole (their centres at its top), so
    # the upper meets the sole as a wall, as a shoe's does, not as an overhang no brush reaches; the
    # heel counter rises to the quarters' top instead of leaving a 2 cm step behind them.
    - {name: toe, type: ellipsoid, half_size_m: [0.05, 0.045, 0.046], centre_m: [0.09, 0, 0.024], region: toe}
    - {name: vamp, type: ellipsoid, half_size_m: [0.08, 0.048, 0.076], centre_m: [0.02, 0, 0.024], region: vamp}
    - {name: quarters, type: box, half_size_m: [0.05, 0.05, 0.045], centre_m: [-0.07, 0, 0.057], region: quarters}
    - {name: heel, type: box, half_size_m: [0.025, 0.048, 0.045], centre_m: [-0.115, 0, 0.057], region: heel}
  # Or, instead of primitives, a scanned shoe already in the shoe frame: a PLY or STL file
  # (relative to this file's folder) and the factor from its units to metres (optional, 1;
  # 0.001 for a scan in millimetres). Its regions are assigned by position along the shoe.
  # mesh: {file: scan.ply, scale: 0.001}
