# The I/O box: the controller's 40 I/O signals on DIN-rail terminals, in KUKA's order
# (thesis 1). Roles tie a signal to what the cell does with it; `normally_closed` inputs read
# 1 while their circuit is whole. Names are what the console shows.
io_box:
  signals:
    - {number: 1, name: "ExtEStop A1", role: estop_external_a, normally_closed: true}
    - {number: 2, name: "ExtEStop A2", role: estop_external_a, normally_closed: true}
    - {number: 3, name: "Partner EStop A (cross-link/jumper)", role: estop_partner, normally_closed: true}
    - {number: 4, name: "Partner EStop out A", role: none}
    - {number: 5, name: "Safety input 5", role: none}
    - {number: 6, name: "Safety input 6", role: none}
    - {number: 7, name: "Safety input 7", role: none}
    - {number: 8, name: "Safety input 8", role: none}
    - {number: 9, name: "Safety 0 V", role: none}
    - {number: 10, name: "ExtEStop B1", role: estop_external_b, normally_closed: true}
    - {number: 11, name: "ExtEStop B2", role: estop_external_b, normally_closed: true}
    - {number: 12, name: "Partner EStop B (cross-link/jumper)", role: estop_partner, normally_closed: true}
    - {number: 13, name: "Partner EStop out B", role: none}
    - {number: 14, name: "Safety input 14", role: none}
    - {number: 15, name: "Safety input 15", role: none}
    - {number: 16, name: "Safety input 16", role: none}
    - {number: 17, name: "Safety input 17", role: none}
    - {number: 18, name: "Safety 0 V", role: none}
    - {number: 19, name: "24 V out", role: none}
    - {number: 20, name: "0 V out", role: none}
    - {number: 21, name: "Brush motor relay", role: brush_output}
    - {number: 22, name: "Digital out 2", role: none}
    - {number: 23, name: "Digital out 3", role: none}
    - {number: 24, name: "Digital out 4", role: none}
    - {number: 25, name: "Digital out 5", role: none}
    - {number: 26, name: "Digital out 6", role: none}
    - {number: 27, name: "Digital out 7", role: none}
    - {number: 28, name: "Digital out 8", role: none}
    - {number: 29, name: "Digital in 1", role: none}
    - {number: 30, name: "Digital in 2", role: none}
    - {number: 31, name: "Digital in 3", role: none}
    - {number: 32, name: "Digital in 4", role: none}
    - {number: 33, name: "Digital in 5", role: none}
    - {number: 34, name: "Digital in 6", role: none}
    - {number: 35, name: "Digital in 7", role: none}
    - {number: 36, name: "Digital in 8", role: none}
    - {number: 37, name: "24 V in", role: none}
    - {number: 38, name: "24 V in", role: none}
    - {number: 39, name: "0 V in", role: none}
    - {number: 40, name: "0 V in", role: none}
