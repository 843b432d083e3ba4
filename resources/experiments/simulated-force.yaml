# Thesis 9.4, simulated forces at P3 (no brush, the extended flange): ±25 N along x, y, z in turn,
# each level held until the deflection settles. K = 1000 N/m with the thesis's K_p, and 500 N/m
# with K_p halved (where its loop oscillated at full gains); both controller modes.
simulated-force:
  axes: [x, y, z]
  cases: [thesis-1000, robust-1000, thesis-500, robust-500]
  force_n: 25
  hold_s: 5      # the thesis's slowest τ (1.46 s at K = 500) settles to 3 % in 5 s
  lead_in_s: 1
