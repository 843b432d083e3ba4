# The core's phrases (core/util/phrase.hpp, marked CAPEK_PHRASE): the details inside its reports.
CS = {
    # The inverse kinematics (core/kinematics)
    'joint %1 outside its limits': 'kloub %1 mimo své meze',
    'shoulder singularity (joints 1 and 3 aligned, or W on the base axis)':
        'singularita ramene (klouby 1 a 3 v zákrytu nebo W na ose základny)',
    'elbow singularity (arm stretched)': 'singularita lokte (natažená paže)',
    'wrist singularity (joints 5 and 7 aligned)': 'singularita zápěstí (klouby 5 a 7 v zákrytu)',
    "unreachable: the wrist point is out of the arm's reach": 'nedosažitelné: bod zápěstí je mimo dosah paže',
    'invalid pose: NaN/Inf, or the rotation is not orthonormal': 'neplatná poloha: NaN/Inf nebo rotace není ortonormální',
    "the robot description is not of the iiwa's structure": 'popis robota nemá strukturu iiwa',
    'unknown': 'neznámé',
    # A straight flange line (core/loop/cartesian_trajectory.cpp)
    'the target pose is not finite': 'cílová poloha není konečná',
    "the robot is not of the iiwa's structure: no analytic IK": 'robot nemá strukturu iiwa: chybí analytická IK',
    'the elbow angle is undefined at the start (arm stretched or wrist on the base axis)':
        'úhel lokte je na začátku neurčený (natažená paže nebo zápěstí na ose základny)',
    'the target elbow angle is not finite': 'cílový úhel lokte není konečný',
    'the line leaves the reachable space at %1 % of its length: configuration changes':
        'přímka opouští dosažitelný prostor v %1 % své délky: mění se konfigurace',
    'the line leaves the reachable space at %1 % of its length: %2':
        'přímka opouští dosažitelný prostor v %1 % své délky: %2',
    # The control loop's refusals of a motion (core/loop/control_loop.cpp)
    'step: A%1 is not a number': 'skok: A%1 není číslo',
    'step: A%1 beyond its joint limit': 'skok: A%1 za mezí kloubu',
    'step: A%1 would travel %2 rad in one cycle, above v_max·T = %3 rad (%4 rad/s × %5 s)':
        'skok: A%1 by za jeden cyklus urazil %2 rad, více než v_max·T = %3 rad (%4 rad/s × %5 s)',
    'stopped: acknowledge first': 'zastaveno: nejprve potvrďte',
    'path: A%1 starts away from the present reference: move to its start first':
        'dráha: A%1 nezačíná u nynější reference: nejprve přejeďte na její začátek',
}
