<?xml version='1.0' encoding='utf-8'?>
<TS version="2.1" language="en_US">
<context>
    <name>Replay</name>
    <message>
        <source>%1: no samples.csv in this folder</source>
        <translation>%1: no samples.csv in this folder</translation>
    </message>
    <message>
        <source>%1: no samples.csv, and %2 other CSV files: open one of them</source>
        <translation>%1: no samples.csv, and %2 other CSV files: open one of them</translation>
    </message>
    <message>
        <source>%1: no such file or folder</source>
        <translation>%1: no such file or folder</translation>
    </message>
    <message>
        <source>no meta.json beside the CSV: settings, tool and fault codes unknown</source>
        <translation>no meta.json beside the CSV: settings, tool and fault codes unknown</translation>
    </message>
</context>
<context>
    <name>ReplayInfo</name>
    <message>
        <source>File</source>
        <translation>File</translation>
    </message>
    <message>
        <source>CSV</source>
        <translation>CSV</translation>
    </message>
    <message>
        <source>Rows</source>
        <translation>Rows</translation>
    </message>
    <message>
        <source>Time</source>
        <translation>Time</translation>
    </message>
    <message>
        <source>%1 s to %2 s</source>
        <translation>%1 s to %2 s</translation>
    </message>
    <message>
        <source>Columns</source>
        <translation>Columns</translation>
    </message>
    <message>
        <source>meta.json</source>
        <translation>meta.json</translation>
    </message>
    <message>
        <source>Program</source>
        <translation>Program</translation>
    </message>
    <message>
        <source>Started (UTC)</source>
        <translation>Started (UTC)</translation>
    </message>
    <message>
        <source>Command line</source>
        <translation>Command line</translation>
    </message>
    <message>
        <source>Period</source>
        <translation>Period</translation>
    </message>
    <message>
        <source>%1 ms</source>
        <translation>%1 ms</translation>
    </message>
    <message>
        <source>Robot</source>
        <translation>Robot</translation>
    </message>
    <message>
        <source>Tool</source>
        <translation>Tool</translation>
    </message>
    <message>
        <source>Controller mode</source>
        <translation>Controller mode</translation>
    </message>
    <message>
        <source>none</source>
        <translation>none</translation>
    </message>
    <message>
        <source>Random seed</source>
        <translation>Random seed</translation>
    </message>
    <message>
        <source>Parameters</source>
        <translation>Parameters</translation>
    </message>
    <message>
        <source>Fault codes</source>
        <translation>Fault codes</translation>
    </message>
    <message>
        <source>Settings</source>
        <translation>Settings</translation>
    </message>
</context>
<context>
    <name>TargetText</name>
    <message>
        <source>Target: %1</source>
        <translation>Target: %1</translation>
    </message>
    <message>
        <source>Target: %1 — %2</source>
        <translation>Target: %1 — %2</translation>
    </message>
    <message>
        <source>Duration: %1</source>
        <translation>Duration: %1</translation>
    </message>
    <message>
        <source>The target is shown in blue in the 3D view.</source>
        <translation>The target is shown in blue in the 3D view.</translation>
    </message>
</context>
<context>
    <name>Texts</name>
    <message>
        <source>no stop</source>
        <translation>no stop</translation>
    </message>
    <message>
        <source>software stop pressed on the console</source>
        <translation>software stop pressed on the console</translation>
    </message>
    <message>
        <source>smartPAD e-stop pressed</source>
        <translation>smartPAD e-stop pressed</translation>
    </message>
    <message>
        <source>external e-stop channels A and B open</source>
        <translation>external e-stop channels A and B open</translation>
    </message>
    <message>
        <source>external channel A open</source>
        <translation>external channel A open</translation>
    </message>
    <message>
        <source>external channel B open</source>
        <translation>external channel B open</translation>
    </message>
    <message>
        <source>partner robot's e-stop pressed, or the jumper plug removed</source>
        <translation>partner robot's e-stop pressed, or the jumper plug removed</translation>
    </message>
    <message>
        <source>robot controller in %1</source>
        <translation>robot controller in %1</translation>
    </message>
    <message>
        <source>drives not all on (%1 %2)</source>
        <translation>drives not all on (%1 %2)</translation>
    </message>
    <message>
        <source>link to the robot lost: no state since the session ended</source>
        <translation>link to the robot lost: no state since the session ended</translation>
    </message>
    <message>
        <source>invalid measurement %1</source>
        <translation>invalid measurement %1</translation>
    </message>
    <message>
        <source>the controller computed an invalid command %1</source>
        <translation>the controller computed an invalid command %1</translation>
    </message>
    <message>
        <source>control period %1 s is not valid</source>
        <translation>control period %1 s is not valid</translation>
    </message>
    <message>
        <source>command step of %1 is %2, more than its velocity limit allows (%3)</source>
        <translation>command step of %1 is %2, more than its velocity limit allows (%3)</translation>
    </message>
    <message>
        <source>%1 commanded to %2, outside its range %3 to %4</source>
        <translation>%1 commanded to %2, outside its range %3 to %4</translation>
    </message>
    <message>
        <source>%1 at %2, within %3 of its limit %4</source>
        <translation>%1 at %2, within %3 of its limit %4</translation>
    </message>
    <message>
        <source>torque %1 N m over the limit %2 N m</source>
        <translation>torque %1 N m over the limit %2 N m</translation>
    </message>
    <message>
        <source>force %1 N over the limit %2 N</source>
        <translation>force %1 N over the limit %2 N</translation>
    </message>
    <message>
        <source>FRI link quality %1 while %2; good or better is needed</source>
        <translation>FRI link quality %1 while %2; good or better is needed</translation>
    </message>
    <message>
        <source>software stop (console)</source>
        <translation>software stop (console)</translation>
    </message>
    <message>
        <source>smartPAD emergency stop</source>
        <translation>smartPAD emergency stop</translation>
    </message>
    <message>
        <source>external emergency stop</source>
        <translation>external emergency stop</translation>
    </message>
    <message>
        <source>partner robot's emergency stop</source>
        <translation>partner robot's emergency stop</translation>
    </message>
    <message>
        <source>robot safety stop</source>
        <translation>robot safety stop</translation>
    </message>
    <message>
        <source>drives off</source>
        <translation>drives off</translation>
    </message>
    <message>
        <source>link silent</source>
        <translation>link silent</translation>
    </message>
    <message>
        <source>non-finite measurement</source>
        <translation>non-finite measurement</translation>
    </message>
    <message>
        <source>non-finite command</source>
        <translation>non-finite command</translation>
    </message>
    <message>
        <source>command step too large</source>
        <translation>command step too large</translation>
    </message>
    <message>
        <source>joint limit margin</source>
        <translation>joint limit margin</translation>
    </message>
    <message>
        <source>force/torque limit</source>
        <translation>force/torque limit</translation>
    </message>
    <message>
        <source>connection quality too low</source>
        <translation>connection quality too low</translation>
    </message>
    <message>
        <source>link lost</source>
        <translation>link lost</translation>
    </message>
    <message>
        <source>unknown (%1)</source>
        <translation>unknown (%1)</translation>
    </message>
    <message>
        <source>normal</source>
        <translation>normal</translation>
    </message>
    <message>
        <source>safety stop 0</source>
        <translation>safety stop 0</translation>
    </message>
    <message>
        <source>safety stop 1</source>
        <translation>safety stop 1</translation>
    </message>
    <message>
        <source>safety stop 2</source>
        <translation>safety stop 2</translation>
    </message>
    <message>
        <source>T1 (reduced speed)</source>
        <translation>T1 (reduced speed)</translation>
    </message>
    <message>
        <source>T2</source>
        <translation>T2</translation>
    </message>
    <message>
        <source>automatic</source>
        <translation>automatic</translation>
    </message>
    <message>
        <source>off</source>
        <translation>off</translation>
    </message>
    <message>
        <source>switching</source>
        <translation>switching</translation>
    </message>
    <message>
        <source>on</source>
        <translation>on</translation>
    </message>
    <message>
        <source>idle</source>
        <translation>idle</translation>
    </message>
    <message>
        <source>monitoring (wait)</source>
        <translation>monitoring (wait)</translation>
    </message>
    <message>
        <source>monitoring (ready)</source>
        <translation>monitoring (ready)</translation>
    </message>
    <message>
        <source>commanding (wait)</source>
        <translation>commanding (wait)</translation>
    </message>
    <message>
        <source>commanding (active)</source>
        <translation>commanding (active)</translation>
    </message>
    <message>
        <source>poor</source>
        <translation>poor</translation>
    </message>
    <message>
        <source>fair</source>
        <translation>fair</translation>
    </message>
    <message>
        <source>good</source>
        <translation>good</translation>
    </message>
    <message>
        <source>excellent</source>
        <translation>excellent</translation>
    </message>
    <message>
        <source>sole</source>
        <translation>sole</translation>
    </message>
    <message>
        <source>toe</source>
        <translation>toe</translation>
    </message>
    <message>
        <source>vamp</source>
        <translation>vamp</translation>
    </message>
    <message>
        <source>quarters</source>
        <translation>quarters</translation>
    </message>
    <message>
        <source>heel</source>
        <translation>heel</translation>
    </message>
    <message>
        <source>about %1 s</source>
        <translation>about %1 s</translation>
    </message>
    <message>
        <source>about %1 min</source>
        <translation>about %1 min</translation>
    </message>
    <message>
        <source>about %1 min %2 s</source>
        <translation>about %1 min %2 s</translation>
    </message>
    <message>
        <source>The arm's first target is shown in blue in the 3D view. Keep clear of the arm.</source>
        <translation>The arm's first target is shown in blue in the 3D view. Keep clear of the arm.</translation>
    </message>
    <message>
        <source>Resume finding the shoe from touch %1 of %2? The brush stays still until the strokes.</source>
        <translation>Resume finding the shoe from touch %1 of %2? The brush stays still until the strokes.</translation>
    </message>
    <message>
        <source>Resume from stroke %1 of %2 (%3)? The brush runs again, pressing %4 N.</source>
        <translation>Resume from stroke %1 of %2 (%3)? The brush runs again, pressing %4 N.</translation>
    </message>
    <message>
        <source>Find the shoe by touching it at %1 points, then brush it where it is: %2 strokes, %3, pressing %4 N, the brush running.</source>
        <translation>Find the shoe by touching it at %1 points, then brush it where it is: %2 strokes, %3, pressing %4 N, the brush running.</translation>
    </message>
    <message>
        <source>Brush the shoe: %1 strokes, %2, pressing %3 N, the brush running.</source>
        <translation>Brush the shoe: %1 strokes, %2, pressing %3 N, the brush running.</translation>
    </message>
    <message>
        <source>across x = %1 mm</source>
        <translation>across x = %1 mm</translation>
    </message>
    <message>
        <source>toe front y = %1 mm</source>
        <translation>toe front y = %1 mm</translation>
    </message>
    <message>
        <source>heel back y = %1 mm</source>
        <translation>heel back y = %1 mm</translation>
    </message>
    <message>
        <source>%1, first half</source>
        <translation>%1, first half</translation>
    </message>
    <message>
        <source>%1, second half</source>
        <translation>%1, second half</translation>
    </message>
    <message>
        <source>touch: heel back</source>
        <translation>touch: heel back</translation>
    </message>
    <message>
        <source>touch: side +y, behind</source>
        <translation>touch: side +y, behind</translation>
    </message>
    <message>
        <source>touch: side +y, in front</source>
        <translation>touch: side +y, in front</translation>
    </message>
    <message>
        <source>touch: top</source>
        <translation>touch: top</translation>
    </message>
    <message>
        <source>touch: toe front</source>
        <translation>touch: toe front</translation>
    </message>
    <message>
        <source>touch: side -y</source>
        <translation>touch: side -y</translation>
    </message>
    <message>
        <source>Jacobian check</source>
        <translation>Jacobian check</translation>
    </message>
    <message>
        <source>Torque model error</source>
        <translation>Torque model error</translation>
    </message>
    <message>
        <source>Joint step response</source>
        <translation>Joint step response</translation>
    </message>
    <message>
        <source>Simulated force</source>
        <translation>Simulated force</translation>
    </message>
    <message>
        <source>Real force</source>
        <translation>Real force</translation>
    </message>
    <message>
        <source>Brush noise</source>
        <translation>Brush noise</translation>
    </message>
    <message>
        <source>Thesis 9.1: deflections x_d in steps along each axis through J⁺; the error of the measured deflection against |x_d|.</source>
        <translation>Thesis 9.1: deflections x_d in steps along each axis through J⁺; the error of the measured deflection against |x_d|.</translation>
    </message>
    <message>
        <source>Thesis 9.2: trajectory T1 without a tool; τ_ext of each joint at rest and in motion, and its spectral peaks.</source>
        <translation>Thesis 9.2: trajectory T1 without a tool; τ_ext of each joint at rest and in motion, and its spectral peaks.</translation>
    </message>
    <message>
        <source>Thesis 9.3: a 0.017 rad step of one joint at P1 and P2; rise and settling time, overshoot, oscillation, model order.</source>
        <translation>Thesis 9.3: a 0.017 rad step of one joint at P1 and P2; rise and settling time, overshoot, oscillation, model order.</translation>
    </message>
    <message>
        <source>Thesis 9.4: ±F simulated along each axis at P3, K = 1000 and 500 (halved gains), both modes; 63 % time constants.</source>
        <translation>Thesis 9.4: ±F simulated along each axis at P3, K = 1000 and 500 (halved gains), both modes; 63 % time constants.</translation>
    </message>
    <message>
        <source>Thesis 9.5: pushes on the flange along each axis, both ways (scripted on the simulated cell); the deflection following the wrench.</source>
        <translation>Thesis 9.5: pushes on the flange along each axis, both ways (scripted on the simulated cell); the deflection following the wrench.</translation>
    </message>
    <message>
        <source>Thesis 9.6: the brush motor on and off at P5; noise frequency, mean and deviation per axis, offset shift; then contact with the shoe.</source>
        <translation>Thesis 9.6: the brush motor on and off at P5; noise frequency, mean and deviation per axis, offset shift; then contact with the shoe.</translation>
    </message>
    <message>
        <source>Axes</source>
        <translation>Axes</translation>
    </message>
    <message>
        <source>Deflections [m]</source>
        <translation>Deflections [m]</translation>
    </message>
    <message>
        <source>Controller mode</source>
        <translation>Controller mode</translation>
    </message>
    <message>
        <source>Stiffness K [N/m]</source>
        <translation>Stiffness K [N/m]</translation>
    </message>
    <message>
        <source>Each level [s]</source>
        <translation>Each level [s]</translation>
    </message>
    <message>
        <source>Averaged [s]</source>
        <translation>Averaged [s]</translation>
    </message>
    <message>
        <source>Poses</source>
        <translation>Poses</translation>
    </message>
    <message>
        <source>Joint</source>
        <translation>Joint</translation>
    </message>
    <message>
        <source>Step [rad]</source>
        <translation>Step [rad]</translation>
    </message>
    <message>
        <source>Before the step [s]</source>
        <translation>Before the step [s]</translation>
    </message>
    <message>
        <source>After the step [s]</source>
        <translation>After the step [s]</translation>
    </message>
    <message>
        <source>Highest model order</source>
        <translation>Highest model order</translation>
    </message>
    <message>
        <source>Push [N]</source>
        <translation>Push [N]</translation>
    </message>
    <message>
        <source>Rise and fall [s]</source>
        <translation>Rise and fall [s]</translation>
    </message>
    <message>
        <source>Push held [s]</source>
        <translation>Push held [s]</translation>
    </message>
    <message>
        <source>Between pushes [s]</source>
        <translation>Between pushes [s]</translation>
    </message>
    <message>
        <source>Cases</source>
        <translation>Cases</translation>
    </message>
    <message>
        <source>Force [N]</source>
        <translation>Force [N]</translation>
    </message>
    <message>
        <source>Before the first step [s]</source>
        <translation>Before the first step [s]</translation>
    </message>
    <message>
        <source>Rests [rad]</source>
        <translation>Rests [rad]</translation>
    </message>
    <message>
        <source>Speed (fraction of v_max)</source>
        <translation>Speed (fraction of v_max)</translation>
    </message>
    <message>
        <source>Each rest [s]</source>
        <translation>Each rest [s]</translation>
    </message>
    <message>
        <source>Settling left out [s]</source>
        <translation>Settling left out [s]</translation>
    </message>
    <message>
        <source>Spectral peaks</source>
        <translation>Spectral peaks</translation>
    </message>
    <message>
        <source>Motor on at [s]</source>
        <translation>Motor on at [s]</translation>
    </message>
    <message>
        <source>Motor off at [s]</source>
        <translation>Motor off at [s]</translation>
    </message>
    <message>
        <source>Recorded after off [s]</source>
        <translation>Recorded after off [s]</translation>
    </message>
    <message>
        <source>Spin-up left out [s]</source>
        <translation>Spin-up left out [s]</translation>
    </message>
    <message>
        <source>Contact pose [rad]</source>
        <translation>Contact pose [rad]</translation>
    </message>
    <message>
        <source>On the shoe [s]</source>
        <translation>On the shoe [s]</translation>
    </message>
    <message>
        <source>K of the translations (K_p scaled by K/1000)</source>
        <translation>K of the translations (K_p scaled by K/1000)</translation>
    </message>
    <message>
        <source>the axes, in turn</source>
        <translation>the axes, in turn</translation>
    </message>
    <message>
        <source>the steps of x_d along each axis [m]</source>
        <translation>the steps of x_d along each axis [m]</translation>
    </message>
    <message>
        <source>the controller mode</source>
        <translation>the controller mode</translation>
    </message>
    <message>
        <source>K of the translations</source>
        <translation>K of the translations</translation>
    </message>
    <message>
        <source>each level [s]</source>
        <translation>each level [s]</translation>
    </message>
    <message>
        <source>the last part of each level, averaged [s]</source>
        <translation>the last part of each level, averaged [s]</translation>
    </message>
    <message>
        <source>the poses, in turn</source>
        <translation>the poses, in turn</translation>
    </message>
    <message>
        <source>the stepped joint, 1–7</source>
        <translation>the stepped joint, 1–7</translation>
    </message>
    <message>
        <source>the step: at most one period's travel at v_max</source>
        <translation>the step: at most one period's travel at v_max</translation>
    </message>
    <message>
        <source>holding before the step [s]</source>
        <translation>holding before the step [s]</translation>
    </message>
    <message>
        <source>recorded after the step [s]</source>
        <translation>recorded after the step [s]</translation>
    </message>
    <message>
        <source>the highest model order tried</source>
        <translation>the highest model order tried</translation>
    </message>
    <message>
        <source>the scripted push's force [N]</source>
        <translation>the scripted push's force [N]</translation>
    </message>
    <message>
        <source>the push's rise and fall [s]</source>
        <translation>the push's rise and fall [s]</translation>
    </message>
    <message>
        <source>the push held [s]</source>
        <translation>the push held [s]</translation>
    </message>
    <message>
        <source>released, between pushes [s]</source>
        <translation>released, between pushes [s]</translation>
    </message>
    <message>
        <source>mode-K: translational stiffness K [N/m]; the thesis mode's K_p scaled by K/1000</source>
        <translation>mode-K: translational stiffness K [N/m]; the thesis mode's K_p scaled by K/1000</translation>
    </message>
    <message>
        <source>the simulated force [N]</source>
        <translation>the simulated force [N]</translation>
    </message>
    <message>
        <source>before the first step [s]</source>
        <translation>before the first step [s]</translation>
    </message>
    <message>
        <source>T1's rests, 7 joints each, in order</source>
        <translation>T1's rests, 7 joints each, in order</translation>
    </message>
    <message>
        <source>of v_max, every move</source>
        <translation>of v_max, every move</translation>
    </message>
    <message>
        <source>each rest [s]</source>
        <translation>each rest [s]</translation>
    </message>
    <message>
        <source>left out of the rest statistics after arriving [s]</source>
        <translation>left out of the rest statistics after arriving [s]</translation>
    </message>
    <message>
        <source>spectral peaks reported per joint</source>
        <translation>spectral peaks reported per joint</translation>
    </message>
    <message>
        <source>motor on at [s]</source>
        <translation>motor on at [s]</translation>
    </message>
    <message>
        <source>motor off at [s], after on_s + 1</source>
        <translation>motor off at [s], after on_s + 1</translation>
    </message>
    <message>
        <source>recorded after switching off [s]</source>
        <translation>recorded after switching off [s]</translation>
    </message>
    <message>
        <source>left out after switching on [s]</source>
        <translation>left out after switching on [s]</translation>
    </message>
    <message>
        <source>the brush on the shoe's vamp</source>
        <translation>the brush on the shoe's vamp</translation>
    </message>
    <message>
        <source>the brush running on the shoe [s]; 0 skips the contact</source>
        <translation>the brush running on the shoe [s]; 0 skips the contact</translation>
    </message>
    <message>
        <source>KUKA FRI client (version to be detected)</source>
        <translation>KUKA FRI client (version to be detected)</translation>
    </message>
    <message>
        <source>KUKA FRI %1 client (detected from %2)</source>
        <translation>KUKA FRI %1 client (detected from %2)</translation>
    </message>
    <message>
        <source>KUKA FRI %1 client</source>
        <translation>KUKA FRI %1 client</translation>
    </message>
    <message>
        <source>%1 on port %2</source>
        <translation>%1 on port %2</translation>
    </message>
    <message>
        <source>, controller %1 (no session yet)</source>
        <translation>, controller %1 (no session yet)</translation>
    </message>
    <message>
        <source>, controller %1</source>
        <translation>, controller %1</translation>
    </message>
    <message>
        <source>a stop is latched (emergency stop or drives off): release and reset it first</source>
        <translation>a stop is latched (emergency stop or drives off): release and reset it first</translation>
    </message>
    <message>
        <source>a stop is latched (%1): acknowledge it first</source>
        <translation>a stop is latched (%1): acknowledge it first</translation>
    </message>
    <message>
        <source>no one to confirm it (a move must be confirmed before the robot moves)</source>
        <translation>no one to confirm it (a move must be confirmed before the robot moves)</translation>
    </message>
    <message>
        <source>not confirmed</source>
        <translation>not confirmed</translation>
    </message>
    <message>
        <source>a stop was latched while the question was open: %1</source>
        <translation>a stop was latched while the question was open: %1</translation>
    </message>
    <message>
        <source>aborted by the operator</source>
        <translation>aborted by the operator</translation>
    </message>
    <message>
        <source>the link ended: %1</source>
        <translation>the link ended: %1</translation>
    </message>
    <message>
        <source>link ended: %1</source>
        <translation>link ended: %1</translation>
    </message>
    <message>
        <source>stopped: %1</source>
        <translation>stopped: %1</translation>
    </message>
    <message>
        <source>cannot record: %1</source>
        <translation>cannot record: %1</translation>
    </message>
    <message>
        <source>recording failed: %1</source>
        <translation>recording failed: %1</translation>
    </message>
    <message>
        <source>settings: %1</source>
        <translation>settings: %1</translation>
    </message>
    <message>
        <source>settings refused: %1</source>
        <translation>settings refused: %1</translation>
    </message>
    <message>
        <source>move refused: %1</source>
        <translation>move refused: %1</translation>
    </message>
    <message>
        <source>motion refused: %1</source>
        <translation>motion refused: %1</translation>
    </message>
    <message>
        <source>the plan has no strokes</source>
        <translation>the plan has no strokes</translation>
    </message>
    <message>
        <source>the plan was made for another period</source>
        <translation>the plan was made for another period</translation>
    </message>
    <message>
        <source>cleaning settings: %1</source>
        <translation>cleaning settings: %1</translation>
    </message>
    <message>
        <source>controller: %1</source>
        <translation>controller: %1</translation>
    </message>
    <message>
        <source>not resumed: %1</source>
        <translation>not resumed: %1</translation>
    </message>
    <message>
        <source>the shoe was not found where its description has it: %1</source>
        <translation>the shoe was not found where its description has it: %1</translation>
    </message>
    <message>
        <source>ended</source>
        <translation>ended</translation>
    </message>
    <message>
        <source>refused: a stop is latched (%1): acknowledge first</source>
        <translation>refused: a stop is latched (%1): acknowledge first</translation>
    </message>
    <message>
        <source>the move to pose %1: %2</source>
        <translation>the move to pose %1: %2</translation>
    </message>
    <message>
        <source>the arm did not come to rest at pose %1</source>
        <translation>the arm did not come to rest at pose %1</translation>
    </message>
    <message>
        <source>pose %1 was disturbed in %2 recordings in a row (its force changed by up to %3 N)</source>
        <translation>pose %1 was disturbed in %2 recordings in a row (its force changed by up to %3 N)</translation>
    </message>
    <message>
        <source>timed out</source>
        <translation>timed out</translation>
    </message>
    <message>
        <source>moving to the start pose</source>
        <translation>moving to the start pose</translation>
    </message>
    <message>
        <source>running</source>
        <translation>running</translation>
    </message>
    <message>
        <source>plots</source>
        <translation>plots</translation>
    </message>
    <message>
        <source>motor off</source>
        <translation>motor off</translation>
    </message>
    <message>
        <source>motor on</source>
        <translation>motor on</translation>
    </message>
    <message>
        <source>onto the shoe</source>
        <translation>onto the shoe</translation>
    </message>
    <message>
        <source>brushing the shoe</source>
        <translation>brushing the shoe</translation>
    </message>
    <message>
        <source>axis %1</source>
        <translation>axis %1</translation>
    </message>
    <message>
        <source>to %1</source>
        <translation>to %1</translation>
    </message>
    <message>
        <source>push the flange along %1</source>
        <translation>push the flange along %1</translation>
    </message>
    <message>
        <source>case %1, axis %2</source>
        <translation>case %1, axis %2</translation>
    </message>
    <message>
        <source>T1: move %1</source>
        <translation>T1: move %1</translation>
    </message>
    <message>
        <source>the parameters file: %1</source>
        <translation>the parameters file: %1</translation>
    </message>
    <message>
        <source>expected key=value, got '%1'</source>
        <translation>expected key=value, got '%1'</translation>
    </message>
    <message>
        <source>unknown parameter (expected one of: %1)</source>
        <translation>unknown parameter (expected one of: %1)</translation>
    </message>
    <message>
        <source>expected one value, not a list</source>
        <translation>expected one value, not a list</translation>
    </message>
    <message>
        <source>expected at least one value</source>
        <translation>expected at least one value</translation>
    </message>
    <message>
        <source>expected a multiple of %1 values, got %2</source>
        <translation>expected a multiple of %1 values, got %2</translation>
    </message>
    <message>
        <source>expected a finite number, got '%1'</source>
        <translation>expected a finite number, got '%1'</translation>
    </message>
    <message>
        <source>must be within [%1, %2], got %3</source>
        <translation>must be within [%1, %2], got %3</translation>
    </message>
    <message>
        <source>expected a non-empty text</source>
        <translation>expected a non-empty text</translation>
    </message>
    <message>
        <source>expected one of %1, got '%2'</source>
        <translation>expected one of %1, got '%2'</translation>
    </message>
    <message>
        <source>Run %1 (thesis %2), moving the robot to its start pose first; the robot moves under the procedure's control.</source>
        <translation>Run %1 (thesis %2), moving the robot to its start pose first; the robot moves under the procedure's control.</translation>
    </message>
    <message>
        <source>Run %1 (thesis %2); the robot moves under the procedure's control.</source>
        <translation>Run %1 (thesis %2); the robot moves under the procedure's control.</translation>
    </message>
    <message>
        <source>Start the FRI application on the smartPAD with this PC as its client (IP and port), then check again.</source>
        <translation>Start the FRI application on the smartPAD with this PC as its client (IP and port), then check again.</translation>
    </message>
    <message>
        <source>Check the FRI configuration (setSendPeriodMilliSec) of the robot application.</source>
        <translation>Check the FRI configuration (setSendPeriodMilliSec) of the robot application.</translation>
    </message>
    <message>
        <source>Set sendPeriod × receiveMultiplier in the robot application to a period the controller settings allow, or correct the settings.</source>
        <translation>Set sendPeriod × receiveMultiplier in the robot application to a period the controller settings allow, or correct the settings.</translation>
    </message>
    <message>
        <source>Look at the smartPAD's FRI messages; a session that ends by itself cannot be commanded.</source>
        <translation>Look at the smartPAD's FRI messages; a session that ends by itself cannot be commanded.</translation>
    </message>
    <message>
        <source>Check the network between this PC and the controller (a direct cable, no switch under load) and this PC's load.</source>
        <translation>Check the network between this PC and the controller (a direct cable, no switch under load) and this PC's load.</translation>
    </message>
    <message>
        <source>Replies were missing: look at this PC's load and the network; run the check again.</source>
        <translation>Replies were missing: look at this PC's load and the network; run the check again.</translation>
    </message>
    <message>
        <source>Run the check on an idle PC, with the real-time priority allowed (ulimit -r), on a direct cable.</source>
        <translation>Run the check on an idle PC, with the real-time priority allowed (ulimit -r), on a direct cable.</translation>
    </message>
    <message>
        <source>Run the check while the robot application holds its position (positionHold).</source>
        <translation>Run the check while the robot application holds its position (positionHold).</translation>
    </message>
    <message>
        <source>Release the stop and acknowledge it on the smartPAD before commanding.</source>
        <translation>Release the stop and acknowledge it on the smartPAD before commanding.</translation>
    </message>
    <message>
        <source>Check the robot application's FRI configuration.</source>
        <translation>Check the robot application's FRI configuration.</translation>
    </message>
    <message>
        <source>Keep the mode selector in one position while the cell runs.</source>
        <translation>Keep the mode selector in one position while the cell runs.</translation>
    </message>
    <message>
        <source>Switch to AUT for the cell's runs (T1 is fine for a first careful motion).</source>
        <translation>Switch to AUT for the cell's runs (T1 is fine for a first careful motion).</translation>
    </message>
    <message>
        <source>Switch the drives on (the robot application's motion enables them) and check again.</source>
        <translation>Switch the drives on (the robot application's motion enables them) and check again.</translation>
    </message>
    <message>
        <source>Use positionHold with a PositionControlMode (or JointImpedanceControlMode) in the robot application.</source>
        <translation>Use positionHold with a PositionControlMode (or JointImpedanceControlMode) in the robot application.</translation>
    </message>
    <message>
        <source>Move the robot away from the limit on the smartPAD (or with the console's limit recovery).</source>
        <translation>Move the robot away from the limit on the smartPAD (or with the console's limit recovery).</translation>
    </message>
    <message>
        <source>Start from a pose farther from the limits (the cell's P3).</source>
        <translation>Start from a pose farther from the limits (the cell's P3).</translation>
    </message>
    <message>
        <source>Add EStop.SmartPad, EStop.ExternalA/B and EStop.Partner to the FRI I/O configuration.</source>
        <translation>Add EStop.SmartPad, EStop.ExternalA/B and EStop.Partner to the FRI I/O configuration.</translation>
    </message>
    <message>
        <source>Release it (or fit the partner jumper plug) and acknowledge on the smartPAD.</source>
        <translation>Release it (or fit the partner jumper plug) and acknowledge on the smartPAD.</translation>
    </message>
    <message>
        <source>Add IOBox.Terminals to the FRI I/O configuration.</source>
        <translation>Add IOBox.Terminals to the FRI I/O configuration.</translation>
    </message>
    <message>
        <source>Check the I/O box's wiring against io/io-box.yaml of the resources (resources/ in the source tree, /usr/share/capek/ installed).</source>
        <translation>Check the I/O box's wiring against io/io-box.yaml of the resources (resources/ in the source tree, /usr/share/capek/ installed).</translation>
    </message>
    <message>
        <source>Switch the brush output off on the smartPAD.</source>
        <translation>Switch the brush output off on the smartPAD.</translation>
    </message>
    <message>
        <source>Check the controller's time synchronisation (NTP) and its load; compare the smartPAD's FRI jitter.</source>
        <translation>Check the controller's time synchronisation (NTP) and its load; compare the smartPAD's FRI jitter.</translation>
    </message>
    <message>
        <source>Check which tool is mounted, or run `capek calibrate --tool %1 --out FILE --robot HOST` and use the calibrated file.</source>
        <translation>Check which tool is mounted, or run `capek calibrate --tool %1 --out FILE --robot HOST` and use the calibrated file.</translation>
    </message>
</context>
<context>
    <name>calibration</name>
    <message>
        <source>%1: cannot be read</source>
        <translation>%1: cannot be read</translation>
    </message>
    <message>
        <source>%1: format: expected "capek-calibration-baseline" (written by capek calibrate --mount none)</source>
        <translation>%1: format: expected "capek-calibration-baseline" (written by capek calibrate --mount none)</translation>
    </message>
    <message>
        <source>%1: %2: expected a number</source>
        <translation>%1: %2: expected a number</translation>
    </message>
    <message>
        <source>%1: %2: expected %3 numbers</source>
        <translation>%1: %2: expected %3 numbers</translation>
    </message>
    <message>
        <source>%1: %2: expected a list of joint vectors</source>
        <translation>%1: %2: expected a list of joint vectors</translation>
    </message>
    <message>
        <source>recorded at %1 poses, this run plans %2 (--poses)</source>
        <translation>recorded at %1 poses, this run plans %2 (--poses)</translation>
    </message>
    <message>
        <source>recorded at other poses (pose %1 differs): run the baseline from the same start pose with the same --poses</source>
        <translation>recorded at other poses (pose %1 differs): run the baseline from the same start pose with the same --poses</translation>
    </message>
    <message>
        <source>at least 6 poses are needed, got %1</source>
        <translation>at least 6 poses are needed, got %1</translation>
    </message>
    <message>
        <source>only %1 orientations are reachable at the calibration point</source>
        <translation>only %1 orientations are reachable at the calibration point</translation>
    </message>
    <message>
        <source>the reachable orientations make a badly conditioned set (condition number %1)</source>
        <translation>the reachable orientations make a badly conditioned set (condition number %1)</translation>
    </message>
    <message>
        <source>neither the brush off nor on: nothing to record</source>
        <translation>neither the brush off nor on: nothing to record</translation>
    </message>
    <message>
        <source>the brush on without a tool: the motor is not mounted</source>
        <translation>the brush on without a tool: the motor is not mounted</translation>
    </message>
    <message>
        <source>the brush on alone needs a baseline: without a motor-off run the motor's switch-on shift cannot be told from the arm's offset (record the brush off and on, or give a baseline)</source>
        <translation>the brush on alone needs a baseline: without a motor-off run the motor's switch-on shift cannot be told from the arm's offset (record the brush off and on, or give a baseline)</translation>
    </message>
    <message>
        <source>a recorded pose holds a value that is not a number</source>
        <translation>a recorded pose holds a value that is not a number</translation>
    </message>
    <message>
        <source>the poses are too alike to separate the unknowns (condition number %1, at most %2): spread the flange's orientations more</source>
        <translation>the poses are too alike to separate the unknowns (condition number %1, at most %2): spread the flange's orientations more</translation>
    </message>
    <message>
        <source>the fitted mass is %1 kg: no tool, or the wrench is wrong</source>
        <translation>the fitted mass is %1 kg: no tool, or the wrench is wrong</translation>
    </message>
    <message>
        <source>the tool's mass less the baseline's is %1 kg</source>
        <translation>the tool's mass less the baseline's is %1 kg</translation>
    </message>
</context>
<context>
    <name>capek::console::ArmView</name>
    <message>
        <source>3D view: no OpenGL on this display</source>
        <translation>3D view: no OpenGL on this display</translation>
    </message>
</context>
<context>
    <name>capek::console::BrushPanel</name>
    <message>
        <source>Brush motor</source>
        <translation>Brush motor</translation>
    </message>
    <message>
        <source>Start the brush motor? It runs until you switch it off (or a stop switches it off); the arm does not move. Keep clear of the brush.</source>
        <translation>Start the brush motor? It runs until you switch it off (or a stop switches it off); the arm does not move. Keep clear of the brush.</translation>
    </message>
    <message>
        <source>Refused: %1</source>
        <translation>Refused: %1</translation>
    </message>
    <message>
        <source>The brush motor's output on the robot; switching on asks first and is refused while stopped</source>
        <translation>The brush motor's output on the robot; switching on asks first and is refused while stopped</translation>
    </message>
    <message>
        <source>What the console asks of the output</source>
        <translation>What the console asks of the output</translation>
    </message>
    <message>
        <source>What the robot reports on the output</source>
        <translation>What the robot reports on the output</translation>
    </message>
    <message>
        <source>From the strongest line of the force spectrum: the brush's unbalance shakes fx</source>
        <translation>From the strongest line of the force spectrum: the brush's unbalance shakes fx</translation>
    </message>
    <message>
        <source>The spread of the measured fx over the last 2 s</source>
        <translation>The spread of the measured fx over the last 2 s</translation>
    </message>
    <message>
        <source>The loop's notch filter on the wrench, at the brush's frequency</source>
        <translation>The loop's notch filter on the wrench, at the brush's frequency</translation>
    </message>
    <message>
        <source>The simulation's own rotor speed, to compare the estimate with</source>
        <translation>The simulation's own rotor speed, to compare the estimate with</translation>
    </message>
    <message>
        <source>Speed from the force spectrum: —</source>
        <translation>Speed from the force spectrum: —</translation>
    </message>
    <message>
        <source>Force noise: —</source>
        <translation>Force noise: —</translation>
    </message>
    <message>
        <source>Speed from the force spectrum: %1 rpm (%2 Hz, %3 N)</source>
        <translation>Speed from the force spectrum: %1 rpm (%2 Hz, %3 N)</translation>
    </message>
    <message>
        <source>Speed from the force spectrum: no brush line</source>
        <translation>Speed from the force spectrum: no brush line</translation>
    </message>
    <message>
        <source>Force noise (fx, σ over 2 s): %1 N</source>
        <translation>Force noise (fx, σ over 2 s): %1 N</translation>
    </message>
    <message>
        <source>Switch brush OFF</source>
        <translation>Switch brush OFF</translation>
    </message>
    <message>
        <source>Switch brush ON…</source>
        <translation>Switch brush ON…</translation>
    </message>
    <message>
        <source>Commanded output: %1</source>
        <translation>Commanded output: %1</translation>
    </message>
    <message>
        <source>on</source>
        <translation>on</translation>
    </message>
    <message>
        <source>off</source>
        <translation>off</translation>
    </message>
    <message>
        <source>Reported by the robot: %1</source>
        <translation>Reported by the robot: %1</translation>
    </message>
    <message>
        <source>stated delay %1 ms</source>
        <translation>stated delay %1 ms</translation>
    </message>
    <message>
        <source>Notch filter: — (the console's loop is not running)</source>
        <translation>Notch filter: — (the console's loop is not running)</translation>
    </message>
    <message>
        <source>Notch filter: inactive (brush off or notch disabled); centre %1 Hz, %2</source>
        <translation>Notch filter: inactive (brush off or notch disabled); centre %1 Hz, %2</translation>
    </message>
    <message>
        <source>Notch filter: active at %1 Hz, tracking the brush at %2 Hz (%3 N); %4</source>
        <translation>Notch filter: active at %1 Hz, tracking the brush at %2 Hz (%3 N); %4</translation>
    </message>
    <message>
        <source>Notch filter: active at %1 Hz, brush frequency not tracked yet; %2</source>
        <translation>Notch filter: active at %1 Hz, brush frequency not tracked yet; %2</translation>
    </message>
    <message>
        <source>Simulated rotor speed (for comparison): %1 rpm</source>
        <translation>Simulated rotor speed (for comparison): %1 rpm</translation>
    </message>
</context>
<context>
    <name>capek::console::CalibrationWizard</name>
    <message>
        <source>Baseline file</source>
        <translation>Baseline file</translation>
    </message>
    <message>
        <source>Calibration baselines (*.json)</source>
        <translation>Calibration baselines (*.json)</translation>
    </message>
    <message>
        <source>Tool calibration</source>
        <translation>Tool calibration</translation>
    </message>
    <message>
        <source>Start</source>
        <translation>Start</translation>
    </message>
    <message>
        <source>&lt; Back</source>
        <translation>&lt; Back</translation>
    </message>
    <message>
        <source>Next &gt;</source>
        <translation>Next &gt;</translation>
    </message>
    <message>
        <source>Finish</source>
        <translation>Finish</translation>
    </message>
    <message>
        <source>Cancel</source>
        <translation>Cancel</translation>
    </message>
    <message>
        <source>Close</source>
        <translation>Close</translation>
    </message>
    <message>
        <source>Calibrate the tool's weight</source>
        <translation>Calibrate the tool's weight</translation>
    </message>
    <message>
        <source>Mass, centre of mass and wrench offset from the wrench at still poses</source>
        <translation>Mass, centre of mass and wrench offset from the wrench at still poses</translation>
    </message>
    <message>
        <source>Poses:</source>
        <translation>Poses:</translation>
    </message>
    <message>
        <source>Brush motor:</source>
        <translation>Brush motor:</translation>
    </message>
    <message>
        <source>off (the weight only)</source>
        <translation>off (the weight only)</translation>
    </message>
    <message>
        <source>on (needs a baseline)</source>
        <translation>on (needs a baseline)</translation>
    </message>
    <message>
        <source>off, then on (the weight and the motor's shift)</source>
        <translation>off, then on (the weight and the motor's shift)</translation>
    </message>
    <message>
        <source>Baseline (optional):</source>
        <translation>Baseline (optional):</translation>
    </message>
    <message>
        <source>a file from capek calibrate --mount none</source>
        <translation>a file from capek calibrate --mount none</translation>
    </message>
    <message>
        <source>Browse…</source>
        <translation>Browse…</translation>
    </message>
    <message>
        <source>Keep the current tool's flange part; the rest is the brush motor</source>
        <translation>Keep the current tool's flange part; the rest is the brush motor</translation>
    </message>
    <message>
        <source>Calibrating</source>
        <translation>Calibrating</translation>
    </message>
    <message>
        <source>Every move is confirmed first; the estimate appears from the sixth pose</source>
        <translation>Every move is confirmed first; the estimate appears from the sixth pose</translation>
    </message>
    <message>
        <source>Abort (the robot holds)</source>
        <translation>Abort (the robot holds)</translation>
    </message>
    <message>
        <source>Pose</source>
        <translation>Pose</translation>
    </message>
    <message>
        <source>Brush</source>
        <translation>Brush</translation>
    </message>
    <message>
        <source>State</source>
        <translation>State</translation>
    </message>
    <message>
        <source>Attempts</source>
        <translation>Attempts</translation>
    </message>
    <message>
        <source>Residual force [N]</source>
        <translation>Residual force [N]</translation>
    </message>
    <message>
        <source>Residual moment [N·m]</source>
        <translation>Residual moment [N·m]</translation>
    </message>
    <message>
        <source>Result</source>
        <translation>Result</translation>
    </message>
    <message>
        <source>The calibrated tool beside the tool the controller uses now</source>
        <translation>The calibrated tool beside the tool the controller uses now</translation>
    </message>
    <message>
        <source>Current: %1</source>
        <translation>Current: %1</translation>
    </message>
    <message>
        <source>Calibrated</source>
        <translation>Calibrated</translation>
    </message>
    <message>
        <source>Save tool file…</source>
        <translation>Save tool file…</translation>
    </message>
    <message>
        <source>Apply to the controller</source>
        <translation>Apply to the controller</translation>
    </message>
    <message>
        <source>&lt;p&gt;The arm moves the tool to &lt;b&gt;%1 orientations&lt;/b&gt; around one point above the shoe stand, waits until it is still and records the wrench at each pose for a second. From these the console finds the tool's mass, centre of mass and the wrench offset, and, with the brush motor running, the motor's switch-on shift. This takes about &lt;b&gt;%2 min&lt;/b&gt;.&lt;/p&gt;&lt;p&gt;&lt;b&gt;The arm moves.&lt;/b&gt; Before every move the target pose is shown in blue in the 3D view and you are asked to confirm. Mount the tool and keep it &lt;b&gt;free&lt;/b&gt;: nothing may touch the tool, the brush or the cable during the recordings (a disturbed recording is repeated).&lt;/p&gt;&lt;p&gt;Abort or Cancel at any step: the robot holds where it is under a latched stop (Acknowledge to continue).&lt;/p&gt;</source>
        <translation>&lt;p&gt;The arm moves the tool to &lt;b&gt;%1 orientations&lt;/b&gt; around one point above the shoe stand, waits until it is still and records the wrench at each pose for a second. From these the console finds the tool's mass, centre of mass and the wrench offset, and, with the brush motor running, the motor's switch-on shift. This takes about &lt;b&gt;%2 min&lt;/b&gt;.&lt;/p&gt;&lt;p&gt;&lt;b&gt;The arm moves.&lt;/b&gt; Before every move the target pose is shown in blue in the 3D view and you are asked to confirm. Mount the tool and keep it &lt;b&gt;free&lt;/b&gt;: nothing may touch the tool, the brush or the cable during the recordings (a disturbed recording is repeated).&lt;/p&gt;&lt;p&gt;Abort or Cancel at any step: the robot holds where it is under a latched stop (Acknowledge to continue).&lt;/p&gt;</translation>
    </message>
    <message>
        <source>A stop is latched: acknowledge it first</source>
        <translation>A stop is latched: acknowledge it first</translation>
    </message>
    <message>
        <source>An experiment is running</source>
        <translation>An experiment is running</translation>
    </message>
    <message>
        <source>Baseline: %1</source>
        <translation>Baseline: %1</translation>
    </message>
    <message>
        <source>No calibration poses from here: %1</source>
        <translation>No calibration poses from here: %1</translation>
    </message>
    <message>
        <source>Baseline: %1 poses, apparent mass %2 kg (the arm's model error), subtracted</source>
        <translation>Baseline: %1 poses, apparent mass %2 kg (the arm's model error), subtracted</translation>
    </message>
    <message>
        <source>No baseline: the arm's model error (about 1 % of the mass) stays in the result</source>
        <translation>No baseline: the arm's model error (about 1 % of the mass) stays in the result</translation>
    </message>
    <message>
        <source>on</source>
        <translation>on</translation>
    </message>
    <message>
        <source>off</source>
        <translation>off</translation>
    </message>
    <message>
        <source>Estimate: from the sixth recorded pose</source>
        <translation>Estimate: from the sixth recorded pose</translation>
    </message>
    <message>
        <source>Not started: %1</source>
        <translation>Not started: %1</translation>
    </message>
    <message>
        <source>Waiting for the first confirmation</source>
        <translation>Waiting for the first confirmation</translation>
    </message>
    <message>
        <source>awaiting confirmation</source>
        <translation>awaiting confirmation</translation>
    </message>
    <message>
        <source>Pose %1 of %2 (brush %3): confirm the move (the target is shown in blue in the 3D view)</source>
        <translation>Pose %1 of %2 (brush %3): confirm the move (the target is shown in blue in the 3D view)</translation>
    </message>
    <message>
        <source>Move the arm to calibration pose %1 of %2 (brush %3)? The target is shown in blue in the 3D view; the arm moves with compliance off. Keep clear of it.</source>
        <translation>Move the arm to calibration pose %1 of %2 (brush %3)? The target is shown in blue in the 3D view; the arm moves with compliance off. Keep clear of it.</translation>
    </message>
    <message>
        <source>Calibration: move the arm?</source>
        <translation>Calibration: move the arm?</translation>
    </message>
    <message>
        <source>not confirmed</source>
        <translation>not confirmed</translation>
    </message>
    <message>
        <source>moving</source>
        <translation>moving</translation>
    </message>
    <message>
        <source>settling</source>
        <translation>settling</translation>
    </message>
    <message>
        <source>recording</source>
        <translation>recording</translation>
    </message>
    <message>
        <source>disturbed: repeating</source>
        <translation>disturbed: repeating</translation>
    </message>
    <message>
        <source>brush spinning up</source>
        <translation>brush spinning up</translation>
    </message>
    <message>
        <source>Pose %1 of %2 (brush %3): %4</source>
        <translation>Pose %1 of %2 (brush %3): %4</translation>
    </message>
    <message>
        <source>recorded</source>
        <translation>recorded</translation>
    </message>
    <message>
        <source>Estimate (brush %1, %2 poses): mass %3 kg, centre of mass %4 mm, offset f %5 N, m %6 N·m; condition number %7</source>
        <translation>Estimate (brush %1, %2 poses): mass %3 kg, centre of mass %4 mm, offset f %5 N, m %6 N·m; condition number %7</translation>
    </message>
    <message>
        <source>Estimate: from the sixth recorded pose (%1 recorded)</source>
        <translation>Estimate: from the sixth recorded pose (%1 recorded)</translation>
    </message>
    <message>
        <source>Completed: %1 recordings, %2 repeated after a disturbance. Next: the result.</source>
        <translation>Completed: %1 recordings, %2 repeated after a disturbance. Next: the result.</translation>
    </message>
    <message>
        <source>Not completed: %1. The robot holds where it is; acknowledge the stop to continue.</source>
        <translation>Not completed: %1. The robot holds where it is; acknowledge the stop to continue.</translation>
    </message>
    <message>
        <source>%1 poses, condition number %2 (refused above %3), largest residual %4 N, %5 recordings repeated; baseline %6.</source>
        <translation>%1 poses, condition number %2 (refused above %3), largest residual %4 N, %5 recordings repeated; baseline %6.</translation>
    </message>
    <message>
        <source>subtracted</source>
        <translation>subtracted</translation>
    </message>
    <message>
        <source>none (the arm's model error is in the result)</source>
        <translation>none (the arm's model error is in the result)</translation>
    </message>
    <message>
        <source>total mass [kg]</source>
        <translation>total mass [kg]</translation>
    </message>
    <message>
        <source>kg</source>
        <translation>kg</translation>
    </message>
    <message>
        <source>centre of mass [mm]</source>
        <translation>centre of mass [mm]</translation>
    </message>
    <message>
        <source>mm</source>
        <translation>mm</translation>
    </message>
    <message>
        <source>%1: mass [kg]</source>
        <translation>%1: mass [kg]</translation>
    </message>
    <message>
        <source>%1: centre of mass [mm]</source>
        <translation>%1: centre of mass [mm]</translation>
    </message>
    <message>
        <source>wrench offset, force [N]</source>
        <translation>wrench offset, force [N]</translation>
    </message>
    <message>
        <source>N</source>
        <translation>N</translation>
    </message>
    <message>
        <source>wrench offset, moment [N·m]</source>
        <translation>wrench offset, moment [N·m]</translation>
    </message>
    <message>
        <source>N·m</source>
        <translation>N·m</translation>
    </message>
    <message>
        <source>brush-on offset, force [N]</source>
        <translation>brush-on offset, force [N]</translation>
    </message>
    <message>
        <source>not measured (kept)</source>
        <translation>not measured (kept)</translation>
    </message>
    <message>
        <source>Changed by %1 (it matters from %2 %3): check the tool before applying it</source>
        <translation>Changed by %1 (it matters from %2 %3): check the tool before applying it</translation>
    </message>
    <message>
        <source>%1 by %2</source>
        <translation>%1 by %2</translation>
    </message>
    <message>
        <source>No difference that matters against the current tool file (mass within %1 kg, centre of mass within %2 mm, offsets within %3 N and %4 N·m).</source>
        <translation>No difference that matters against the current tool file (mass within %1 kg, centre of mass within %2 mm, offsets within %3 N and %4 N·m).</translation>
    </message>
    <message>
        <source>Differences that matter (highlighted): %1. Check the tool's mounting before applying it.</source>
        <translation>Differences that matter (highlighted): %1. Check the tool's mounting before applying it.</translation>
    </message>
    <message>
        <source>no calibrated tool</source>
        <translation>no calibrated tool</translation>
    </message>
    <message>
        <source>%1: cannot be written</source>
        <translation>%1: cannot be written</translation>
    </message>
    <message>
        <source>%1 saved, but the report %2 cannot be written</source>
        <translation>%1 saved, but the report %2 cannot be written</translation>
    </message>
    <message>
        <source>Saved the tool file to %1 and the report to %2</source>
        <translation>Saved the tool file to %1 and the report to %2</translation>
    </message>
    <message>
        <source>Save the tool file</source>
        <translation>Save the tool file</translation>
    </message>
    <message>
        <source>Tool files (*.yaml)</source>
        <translation>Tool files (*.yaml)</translation>
    </message>
    <message>
        <source>Applied: the controller compensates the calibrated tool (%1 kg) from its next cycle</source>
        <translation>Applied: the controller compensates the calibrated tool (%1 kg) from its next cycle</translation>
    </message>
    <message>
        <source>Apply the calibrated tool?</source>
        <translation>Apply the calibrated tool?</translation>
    </message>
    <message>
        <source>Apply the calibrated tool (%1 kg) to the controller? The compensated force changes at once; with compliance on the arm may move by the difference.</source>
        <translation>Apply the calibrated tool (%1 kg) to the controller? The compensated force changes at once; with compliance on the arm may move by the difference.</translation>
    </message>
    <message>
        <source>Not applied: %1</source>
        <translation>Not applied: %1</translation>
    </message>
    <message>
        <source>Calibration completed</source>
        <translation>Calibration completed</translation>
    </message>
    <message>
        <source>Calibration not completed</source>
        <translation>Calibration not completed</translation>
    </message>
    <message>
        <source>Not completed: %1. The robot holds where it is.</source>
        <translation>Not completed: %1. The robot holds where it is.</translation>
    </message>
</context>
<context>
    <name>capek::console::CheckDialog</name>
    <message>
        <source>Folder for the check reports</source>
        <translation>Folder for the check reports</translation>
    </message>
    <message>
        <source>Choose a folder for the report.</source>
        <translation>Choose a folder for the report.</translation>
    </message>
    <message>
        <source>Not started: %1</source>
        <translation>Not started: %1</translation>
    </message>
    <message>
        <source>Checking… the robot is answered with its own position; nothing moves.</source>
        <translation>Checking… the robot is answered with its own position; nothing moves.</translation>
    </message>
    <message>
        <source>Check connection</source>
        <translation>Check connection</translation>
    </message>
    <message>
        <source>A monitor-only session before anything moves: the console answers the robot with its own position and never commands motion, then judges the period, the connection's quality and latency, the robot's state and modes, the joints' margins, the payload against the tool file, the e-stops and I/O, and the controller's clock.</source>
        <translation>A monitor-only session before anything moves: the console answers the robot with its own position and never commands motion, then judges the period, the connection's quality and latency, the robot's state and modes, the joints' margins, the payload against the tool file, the e-stops and I/O, and the controller's clock.</translation>
    </message>
    <message>
        <source>Duration</source>
        <translation>Duration</translation>
    </message>
    <message>
        <source>Report folder</source>
        <translation>Report folder</translation>
    </message>
    <message>
        <source>Choose…</source>
        <translation>Choose…</translation>
    </message>
    <message>
        <source>Start check</source>
        <translation>Start check</translation>
    </message>
    <message>
        <source>Close</source>
        <translation>Close</translation>
    </message>
    <message>
        <source>Finding</source>
        <translation>Finding</translation>
    </message>
    <message>
        <source>Verdict</source>
        <translation>Verdict</translation>
    </message>
    <message>
        <source>Figure</source>
        <translation>Figure</translation>
    </message>
    <message>
        <source>The check runs over FRI only: start the console with --robot HOST[:PORT].</source>
        <translation>The check runs over FRI only: start the console with --robot HOST[:PORT].</translation>
    </message>
    <message>
        <source>Waiting for the robot's FRI session…</source>
        <translation>Waiting for the robot's FRI session…</translation>
    </message>
    <message>
        <source>Connection</source>
        <translation>Connection</translation>
    </message>
    <message>
        <source>Period and receive multiplier</source>
        <translation>Period and receive multiplier</translation>
    </message>
    <message>
        <source>Connection quality</source>
        <translation>Connection quality</translation>
    </message>
    <message>
        <source>Reply latency and missed periods</source>
        <translation>Reply latency and missed periods</translation>
    </message>
    <message>
        <source>Session and motion</source>
        <translation>Session and motion</translation>
    </message>
    <message>
        <source>Safety state</source>
        <translation>Safety state</translation>
    </message>
    <message>
        <source>Operation mode</source>
        <translation>Operation mode</translation>
    </message>
    <message>
        <source>Drives</source>
        <translation>Drives</translation>
    </message>
    <message>
        <source>Control mode</source>
        <translation>Control mode</translation>
    </message>
    <message>
        <source>Joints and limit margins</source>
        <translation>Joints and limit margins</translation>
    </message>
    <message>
        <source>Payload (τ_ext at rest against the tool file)</source>
        <translation>Payload (τ_ext at rest against the tool file)</translation>
    </message>
    <message>
        <source>E-stop circuits</source>
        <translation>E-stop circuits</translation>
    </message>
    <message>
        <source>I/O box signals</source>
        <translation>I/O box signals</translation>
    </message>
    <message>
        <source>Clock and timestamp regularity</source>
        <translation>Clock and timestamp regularity</translation>
    </message>
    <message>
        <source>pass</source>
        <translation>pass</translation>
    </message>
    <message>
        <source>warn</source>
        <translation>warn</translation>
    </message>
    <message>
        <source>fail</source>
        <translation>fail</translation>
    </message>
    <message>
        <source>PASS</source>
        <translation>PASS</translation>
    </message>
    <message>
        <source>WARN</source>
        <translation>WARN</translation>
    </message>
    <message>
        <source>FAIL</source>
        <translation>FAIL</translation>
    </message>
    <message>
        <source>Result: %1. Report: %2</source>
        <translation>Result: %1. Report: %2</translation>
    </message>
    <message>
        <source>Result: %1. The report could not be written: %2</source>
        <translation>Result: %1. The report could not be written: %2</translation>
    </message>
</context>
<context>
    <name>capek::console::CleanPanel</name>
    <message>
        <source>N, last %1 s</source>
        <translation>N, last %1 s</translation>
    </message>
    <message>
        <source>Open a shoe file</source>
        <translation>Open a shoe file</translation>
    </message>
    <message>
        <source>Shoe files (*.yaml *.yml);;All files (*)</source>
        <translation>Shoe files (*.yaml *.yml);;All files (*)</translation>
    </message>
    <message>
        <source>Cannot use %1:
%2</source>
        <translation>Cannot use %1:
%2</translation>
    </message>
    <message>
        <source>%1 strokes, %2 (estimated), on %3</source>
        <translation>%1 strokes, %2 (estimated), on %3</translation>
    </message>
    <message>
        <source>Planned where the touches found the shoe.</source>
        <translation>Planned where the touches found the shoe.</translation>
    </message>
    <message>
        <source>First %1 touches find where the shoe really is; the strokes are then planned there.</source>
        <translation>First %1 touches find where the shoe really is; the strokes are then planned there.</translation>
    </message>
    <message>
        <source>The shoe is set down where it is shown in blue when the run starts.</source>
        <translation>The shoe is set down where it is shown in blue when the run starts.</translation>
    </message>
    <message>
        <source>%1. %2 (%3, %4 s)</source>
        <translation>%1. %2 (%3, %4 s)</translation>
    </message>
    <message>
        <source>Running…</source>
        <translation>Running…</translation>
    </message>
    <message>
        <source>Resume the cleaning?</source>
        <translation>Resume the cleaning?</translation>
    </message>
    <message>
        <source>Clean the shoe?</source>
        <translation>Clean the shoe?</translation>
    </message>
    <message>
        <source>First target: %1</source>
        <translation>First target: %1</translation>
    </message>
    <message>
        <source>Refused: %1</source>
        <translation>Refused: %1</translation>
    </message>
    <message>
        <source>Completed: %1 of %2 strokes brushed.</source>
        <translation>Completed: %1 of %2 strokes brushed.</translation>
    </message>
    <message>
        <source>Aborted in stroke %1 of %2: %3</source>
        <translation>Aborted in stroke %1 of %2: %3</translation>
    </message>
    <message>
        <source>Not completed (stroke %1 of %2): %3</source>
        <translation>Not completed (stroke %1 of %2): %3</translation>
    </message>
    <message>
        <source>Resumed after a stop: %1×</source>
        <translation>Resumed after a stop: %1×</translation>
    </message>
    <message>
        <source>Shoe found %1, %2, %3 mm and %4° from where expected (fit %5 mm RMS); the strokes planned there.</source>
        <translation>Shoe found %1, %2, %3 mm and %4° from where expected (fit %5 mm RMS); the strokes planned there.</translation>
    </message>
    <message>
        <source>Normal-force RMS error: %1 N (target ≤ 1 N)</source>
        <translation>Normal-force RMS error: %1 N (target ≤ 1 N)</translation>
    </message>
    <message>
        <source>Largest contact force: %1 N</source>
        <translation>Largest contact force: %1 N</translation>
    </message>
    <message>
        <source>Upper brushed: %1 % (target ≥ 95 %)</source>
        <translation>Upper brushed: %1 % (target ≥ 95 %)</translation>
    </message>
    <message>
        <source>Duration: %1 s (estimated %2 s)</source>
        <translation>Duration: %1 s (estimated %2 s)</translation>
    </message>
    <message>
        <source>Forces from the physics (the simulated contact force).</source>
        <translation>Forces from the physics (the simulated contact force).</translation>
    </message>
    <message>
        <source>Forces from the controller's estimate (its wrench along the planned normal).</source>
        <translation>Forces from the controller's estimate (its wrench along the planned normal).</translation>
    </message>
    <message>
        <source>Files in %1: %2</source>
        <translation>Files in %1: %2</translation>
    </message>
    <message>
        <source>Figures: %1</source>
        <translation>Figures: %1</translation>
    </message>
    <message>
        <source>Shoe</source>
        <translation>Shoe</translation>
    </message>
    <message>
        <source>%1 (%2)</source>
        <translation>%1 (%2)</translation>
    </message>
    <message>
        <source>Built-in</source>
        <translation>Built-in</translation>
    </message>
    <message>
        <source>Open…</source>
        <translation>Open…</translation>
    </message>
    <message>
        <source>Brushing</source>
        <translation>Brushing</translation>
    </message>
    <message>
        <source>Force [N]</source>
        <translation>Force [N]</translation>
    </message>
    <message>
        <source>Limit [N]</source>
        <translation>Limit [N]</translation>
    </message>
    <message>
        <source>Speed [mm/s]</source>
        <translation>Speed [mm/s]</translation>
    </message>
    <message>
        <source>Spacing [mm]</source>
        <translation>Spacing [mm]</translation>
    </message>
    <message>
        <source>The normal force the brush presses with, 1–30 N</source>
        <translation>The normal force the brush presses with, 1–30 N</translation>
    </message>
    <message>
        <source>Above this force the arm stops (latched)</source>
        <translation>Above this force the arm stops (latched)</translation>
    </message>
    <message>
        <source>The roller's speed along a stroke</source>
        <translation>The roller's speed along a stroke</translation>
    </message>
    <message>
        <source>The distance between neighbouring strokes</source>
        <translation>The distance between neighbouring strokes</translation>
    </message>
    <message>
        <source>Shoe shift (simulated cell)</source>
        <translation>Shoe shift (simulated cell)</translation>
    </message>
    <message>
        <source>dx [mm]</source>
        <translation>dx [mm]</translation>
    </message>
    <message>
        <source>dy [mm]</source>
        <translation>dy [mm]</translation>
    </message>
    <message>
        <source>dz [mm]</source>
        <translation>dz [mm]</translation>
    </message>
    <message>
        <source>yaw [°]</source>
        <translation>yaw [°]</translation>
    </message>
    <message>
        <source>Only with the embedded simulated cell: on the robot the shoe is where it stands.</source>
        <translation>Only with the embedded simulated cell: on the robot the shoe is where it stands.</translation>
    </message>
    <message>
        <source>Clean the shoe</source>
        <translation>Clean the shoe</translation>
    </message>
    <message>
        <source>Output folder</source>
        <translation>Output folder</translation>
    </message>
    <message>
        <source>Preview</source>
        <translation>Preview</translation>
    </message>
    <message>
        <source>Plan the strokes and show them in the 3D view; nothing moves</source>
        <translation>Plan the strokes and show them in the 3D view; nothing moves</translation>
    </message>
    <message>
        <source>The built-in test shoe</source>
        <translation>The built-in test shoe</translation>
    </message>
    <message>
        <source>A shoe description (YAML) or a scanned mesh</source>
        <translation>A shoe description (YAML) or a scanned mesh</translation>
    </message>
    <message>
        <source>Each cleaning writes a new subfolder here</source>
        <translation>Each cleaning writes a new subfolder here</translation>
    </message>
    <message>
        <source>Ends the cleaning; the arm holds where it is</source>
        <translation>Ends the cleaning; the arm holds where it is</translation>
    </message>
    <message>
        <source>Moves the simulated shoe away from where the plan expects it</source>
        <translation>Moves the simulated shoe away from where the plan expects it</translation>
    </message>
    <message>
        <source>Run…</source>
        <translation>Run…</translation>
    </message>
    <message>
        <source>Abort</source>
        <translation>Abort</translation>
    </message>
    <message>
        <source>Overall</source>
        <translation>Overall</translation>
    </message>
    <message>
        <source>The plan cannot be made: %1</source>
        <translation>The plan cannot be made: %1</translation>
    </message>
    <message>
        <source>Preview plans the strokes (nothing moves).</source>
        <translation>Preview plans the strokes (nothing moves).</translation>
    </message>
    <message>
        <source>Acknowledge the stop first</source>
        <translation>Acknowledge the stop first</translation>
    </message>
    <message>
        <source>Brushes the shoe (asks first)</source>
        <translation>Brushes the shoe (asks first)</translation>
    </message>
    <message>
        <source>Finding the shoe: touch %1 of %2 (the brush still)</source>
        <translation>Finding the shoe: touch %1 of %2 (the brush still)</translation>
    </message>
    <message>
        <source>Waiting for confirmation</source>
        <translation>Waiting for confirmation</translation>
    </message>
    <message>
        <source>Stroke %1 of %2: %3</source>
        <translation>Stroke %1 of %2: %3</translation>
    </message>
    <message>
        <source>Stopped: acknowledge to be asked whether to resume from it</source>
        <translation>Stopped: acknowledge to be asked whether to resume from it</translation>
    </message>
    <message>
        <source>Where the shoe really stands against where the plan expects it: the plan does not know the shift; the touches find the shoe and the force its surface.</source>
        <translation>Where the shoe really stands against where the plan expects it: the plan does not know the shift; the touches find the shoe and the force its surface.</translation>
    </message>
    <message>
        <source>%1 %</source>
        <translation>%1 %</translation>
    </message>
    <message>
        <source>Normal force: %1 N (reference %2 N; %3)</source>
        <translation>Normal force: %1 N (reference %2 N; %3)</translation>
    </message>
    <message>
        <source>the simulated contact force</source>
        <translation>the simulated contact force</translation>
    </message>
    <message>
        <source>the controller's estimate</source>
        <translation>the controller's estimate</translation>
    </message>
    <message>
        <source>Coverage: %1 % of the upper (%2 of %3 cells brushed; green in the 3D view)</source>
        <translation>Coverage: %1 % of the upper (%2 of %3 cells brushed; green in the 3D view)</translation>
    </message>
    <message>
        <source>Planning the strokes…</source>
        <translation>Planning the strokes…</translation>
    </message>
    <message>
        <source>Aborted before it started: %1</source>
        <translation>Aborted before it started: %1</translation>
    </message>
    <message>
        <source>the built-in shoe</source>
        <translation>the built-in shoe</translation>
    </message>
    <message>
        <source>built-in</source>
        <translation>built-in</translation>
    </message>
</context>
<context>
    <name>capek::console::Confirmation</name>
    <message>
        <source>&amp;Yes</source>
        <translation>&amp;Yes</translation>
    </message>
    <message>
        <source>&amp;No</source>
        <translation>&amp;No</translation>
    </message>
</context>
<context>
    <name>capek::console::ControllerFacade</name>
    <message>
        <source>unknown pose '%1'</source>
        <translation>unknown pose '%1'</translation>
    </message>
    <message>
        <source>no built-in tool for the cell's mount</source>
        <translation>no built-in tool for the cell's mount</translation>
    </message>
    <message>
        <source>period_s: must be the link's period, %1 s</source>
        <translation>period_s: must be the link's period, %1 s</translation>
    </message>
    <message>
        <source>an experiment, a calibration or a cleaning is running: apply the settings after it</source>
        <translation>an experiment, a calibration or a cleaning is running: apply the settings after it</translation>
    </message>
    <message>
        <source>no session with the robot: waiting for it</source>
        <translation>no session with the robot: waiting for it</translation>
    </message>
    <message>
        <source>the robot's session is refused: %1</source>
        <translation>the robot's session is refused: %1</translation>
    </message>
    <message>
        <source>the robot is stopped: acknowledge the stop first</source>
        <translation>the robot is stopped: acknowledge the stop first</translation>
    </message>
    <message>
        <source>an experiment is running</source>
        <translation>an experiment is running</translation>
    </message>
    <message>
        <source>a calibration is running</source>
        <translation>a calibration is running</translation>
    </message>
    <message>
        <source>a cleaning is running</source>
        <translation>a cleaning is running</translation>
    </message>
    <message>
        <source>the connection check is running</source>
        <translation>the connection check is running</translation>
    </message>
    <message>
        <source>the target is outside the joint limits</source>
        <translation>the target is outside the joint limits</translation>
    </message>
    <message>
        <source>the connection check runs over FRI only (start the console with --robot)</source>
        <translation>the connection check runs over FRI only (start the console with --robot)</translation>
    </message>
    <message>
        <source>an experiment, a calibration, a cleaning or a check is running</source>
        <translation>an experiment, a calibration, a cleaning or a check is running</translation>
    </message>
    <message>
        <source>the robot is moving: start the check once it holds</source>
        <translation>the robot is moving: start the check once it holds</translation>
    </message>
    <message>
        <source>the duration must be 0.5–3600 s</source>
        <translation>the duration must be 0.5–3600 s</translation>
    </message>
    <message>
        <source>no folder for the report</source>
        <translation>no folder for the report</translation>
    </message>
    <message>
        <source>cannot make the folder %1</source>
        <translation>cannot make the folder %1</translation>
    </message>
    <message>
        <source>an experiment, a calibration or a cleaning is already running</source>
        <translation>an experiment, a calibration or a cleaning is already running</translation>
    </message>
    <message>
        <source>unknown experiment '%1'</source>
        <translation>unknown experiment '%1'</translation>
    </message>
    <message>
        <source>an experiment, a calibration or a cleaning is running</source>
        <translation>an experiment, a calibration or a cleaning is running</translation>
    </message>
    <message>
        <source>Refused: %1</source>
        <translation>Refused: %1</translation>
    </message>
    <message>
        <source>Completed.</source>
        <translation>Completed.</translation>
    </message>
    <message>
        <source>Aborted: %1</source>
        <translation>Aborted: %1</translation>
    </message>
    <message>
        <source>%1 samples, %2 drops</source>
        <translation>%1 samples, %2 drops</translation>
    </message>
    <message>
        <source>the shoe's shift is the simulated cell's: on the robot the shoe is where it stands</source>
        <translation>the shoe's shift is the simulated cell's: on the robot the shoe is where it stands</translation>
    </message>
    <message>
        <source>%1 is a scanned mesh: the simulated cell builds shoes from primitives only; brush it on the robot</source>
        <translation>%1 is a scanned mesh: the simulated cell builds shoes from primitives only; brush it on the robot</translation>
    </message>
    <message>
        <source>a plan is being made: wait for it</source>
        <translation>a plan is being made: wait for it</translation>
    </message>
</context>
<context>
    <name>capek::console::ExperimentForm</name>
    <message>
        <source>unknown experiment</source>
        <translation>unknown experiment</translation>
    </message>
</context>
<context>
    <name>capek::console::ExperimentsPanel</name>
    <message>
        <source>unknown pose %1</source>
        <translation>unknown pose %1</translation>
    </message>
    <message>
        <source>Move the robot</source>
        <translation>Move the robot</translation>
    </message>
    <message>
        <source>Move the arm to %1 now?</source>
        <translation>Move the arm to %1 now?</translation>
    </message>
    <message>
        <source>Running…</source>
        <translation>Running…</translation>
    </message>
    <message>
        <source>Motion</source>
        <translation>Motion</translation>
    </message>
    <message>
        <source>Pose</source>
        <translation>Pose</translation>
    </message>
    <message>
        <source>Move…</source>
        <translation>Move…</translation>
    </message>
    <message>
        <source>Run an experiment</source>
        <translation>Run an experiment</translation>
    </message>
    <message>
        <source>The brush motor runs during the experiment.</source>
        <translation>The brush motor runs during the experiment.</translation>
    </message>
    <message>
        <source>Start?</source>
        <translation>Start?</translation>
    </message>
    <message>
        <source>Calibrate tool…</source>
        <translation>Calibrate tool…</translation>
    </message>
    <message>
        <source>Experiments (thesis chapter 9)</source>
        <translation>Experiments (thesis chapter 9)</translation>
    </message>
    <message>
        <source>Experiment</source>
        <translation>Experiment</translation>
    </message>
    <message>
        <source>Output folder</source>
        <translation>Output folder</translation>
    </message>
    <message>
        <source>Run…</source>
        <translation>Run…</translation>
    </message>
    <message>
        <source>Abort</source>
        <translation>Abort</translation>
    </message>
    <message>
        <source>Open output folder</source>
        <translation>Open output folder</translation>
    </message>
    <message>
        <source>The named poses (resources/poses.yaml)</source>
        <translation>The named poses (resources/poses.yaml)</translation>
    </message>
    <message>
        <source>Measure the tool's mass and centre of mass (the arm moves, after confirmation)</source>
        <translation>Measure the tool's mass and centre of mass (the arm moves, after confirmation)</translation>
    </message>
    <message>
        <source>The procedures of the thesis's chapter 9</source>
        <translation>The procedures of the thesis's chapter 9</translation>
    </message>
    <message>
        <source>Each run writes a new subfolder here</source>
        <translation>Each run writes a new subfolder here</translation>
    </message>
    <message>
        <source>Shows the experiment's plan and asks before anything moves</source>
        <translation>Shows the experiment's plan and asks before anything moves</translation>
    </message>
    <message>
        <source>Ends the experiment; the arm holds where it is</source>
        <translation>Ends the experiment; the arm holds where it is</translation>
    </message>
    <message>
        <source>The last run's folder</source>
        <translation>The last run's folder</translation>
    </message>
    <message>
        <source>%1 %</source>
        <translation>%1 %</translation>
    </message>
    <message>
        <source>waiting for confirmation</source>
        <translation>waiting for confirmation</translation>
    </message>
    <message>
        <source>Phase: %1</source>
        <translation>Phase: %1</translation>
    </message>
    <message>
        <source>Fix the marked parameter first</source>
        <translation>Fix the marked parameter first</translation>
    </message>
    <message>
        <source>Acknowledge the stop first</source>
        <translation>Acknowledge the stop first</translation>
    </message>
    <message>
        <source>Moves the arm to the pose (asks first)</source>
        <translation>Moves the arm to the pose (asks first)</translation>
    </message>
    <message>
        <source>Waiting for confirmation…</source>
        <translation>Waiting for confirmation…</translation>
    </message>
</context>
<context>
    <name>capek::console::HelpMenu</name>
    <message>
        <source>About Capek Console</source>
        <translation>About Capek Console</translation>
    </message>
    <message>
        <source>Keyboard shortcuts</source>
        <translation>Keyboard shortcuts</translation>
    </message>
    <message>
        <source>Operator guide</source>
        <translation>Operator guide</translation>
    </message>
    <message>
        <source>3D view: mouse controls</source>
        <translation>3D view: mouse controls</translation>
    </message>
    <message>
        <source>&lt;p&gt;The operator console of the KUKA LBR iiwa 7 shoe-cleaning cell.&lt;/p&gt;</source>
        <translation>&lt;p&gt;The operator console of the KUKA LBR iiwa 7 shoe-cleaning cell.&lt;/p&gt;</translation>
    </message>
    <message>
        <source>Version</source>
        <translation>Version</translation>
    </message>
    <message>
        <source>Build</source>
        <translation>Build</translation>
    </message>
    <message>
        <source>%1, built %2 %3</source>
        <translation>%1, built %2 %3</translation>
    </message>
    <message>
        <source>Qt</source>
        <translation>Qt</translation>
    </message>
    <message>
        <source>%1 (built with %2)</source>
        <translation>%1 (built with %2)</translation>
    </message>
    <message>
        <source>Connection</source>
        <translation>Connection</translation>
    </message>
    <message>
        <source>Esc</source>
        <translation>Esc</translation>
    </message>
    <message>
        <source>Software stop, from any window of the console (not the hardware emergency stop)</source>
        <translation>Software stop, from any window of the console (not the hardware emergency stop)</translation>
    </message>
    <message>
        <source>F1</source>
        <translation>F1</translation>
    </message>
    <message>
        <source>This operator guide</source>
        <translation>This operator guide</translation>
    </message>
    <message>
        <source>Alt+F, Alt+V, Alt+L, Alt+S, Alt+H</source>
        <translation>Alt+F, Alt+V, Alt+L, Alt+S, Alt+H</translation>
    </message>
    <message>
        <source>The menus: File, View, Language, Settings, Help</source>
        <translation>The menus: File, View, Language, Settings, Help</translation>
    </message>
    <message>
        <source>Tab, Shift+Tab</source>
        <translation>Tab, Shift+Tab</translation>
    </message>
    <message>
        <source>The next or previous field or button</source>
        <translation>The next or previous field or button</translation>
    </message>
    <message>
        <source>Space</source>
        <translation>Space</translation>
    </message>
    <message>
        <source>Presses the focused button</source>
        <translation>Presses the focused button</translation>
    </message>
    <message>
        <source>Y, N (in a confirmation)</source>
        <translation>Y, N (in a confirmation)</translation>
    </message>
    <message>
        <source>Yes, No; Esc or Enter answers No (the default)</source>
        <translation>Yes, No; Esc or Enter answers No (the default)</translation>
    </message>
    <message>
        <source>&lt;h3&gt;Start&lt;/h3&gt;&lt;p&gt;The console starts on the embedded simulated cell, or on the robot with &lt;tt&gt;--robot HOST[:PORT]&lt;/tt&gt;. The banner at the top says whether the robot runs or is stopped. On the robot, run &lt;b&gt;Settings → Check connection…&lt;/b&gt; before the first move: nothing moves during the check. The stiffness editor offers the settings file used last; nothing is applied until you press Apply.&lt;/p&gt;</source>
        <translation>&lt;h3&gt;Start&lt;/h3&gt;&lt;p&gt;The console starts on the embedded simulated cell, or on the robot with &lt;tt&gt;--robot HOST[:PORT]&lt;/tt&gt;. The banner at the top says whether the robot runs or is stopped. On the robot, run &lt;b&gt;Settings → Check connection…&lt;/b&gt; before the first move: nothing moves during the check. The stiffness editor offers the settings file used last; nothing is applied until you press Apply.&lt;/p&gt;</translation>
    </message>
    <message>
        <source>&lt;h3&gt;Stop and acknowledge&lt;/h3&gt;&lt;p&gt;&lt;b&gt;SOFTWARE STOP (Esc)&lt;/b&gt; latches a stop: the arm holds. It is not the emergency stop: in danger use the smartPAD's or the cell's emergency stop. After any stop, release and reset the emergency stop, then press &lt;b&gt;Acknowledge&lt;/b&gt;. Nothing asked before the stop continues by itself.&lt;/p&gt;</source>
        <translation>&lt;h3&gt;Stop and acknowledge&lt;/h3&gt;&lt;p&gt;&lt;b&gt;SOFTWARE STOP (Esc)&lt;/b&gt; latches a stop: the arm holds. It is not the emergency stop: in danger use the smartPAD's or the cell's emergency stop. After any stop, release and reset the emergency stop, then press &lt;b&gt;Acknowledge&lt;/b&gt;. Nothing asked before the stop continues by itself.&lt;/p&gt;</translation>
    </message>
    <message>
        <source>&lt;h3&gt;Calibration&lt;/h3&gt;&lt;p&gt;&lt;b&gt;Calibrate tool…&lt;/b&gt; measures the tool's mass, centre of mass and offsets. The wizard moves the arm pose by pose, each move confirmed with its target shown in blue. Keep the tool free: nothing may touch it. Save or Apply the result at the end.&lt;/p&gt;</source>
        <translation>&lt;h3&gt;Calibration&lt;/h3&gt;&lt;p&gt;&lt;b&gt;Calibrate tool…&lt;/b&gt; measures the tool's mass, centre of mass and offsets. The wizard moves the arm pose by pose, each move confirmed with its target shown in blue. Keep the tool free: nothing may touch it. Save or Apply the result at the end.&lt;/p&gt;</translation>
    </message>
    <message>
        <source>&lt;h3&gt;Recording&lt;/h3&gt;&lt;p&gt;In &lt;b&gt;Recording&lt;/b&gt; choose a folder and start: every control cycle goes to samples.csv, with meta.json beside it. Experiments and cleanings record their own runs as well.&lt;/p&gt;</source>
        <translation>&lt;h3&gt;Recording&lt;/h3&gt;&lt;p&gt;In &lt;b&gt;Recording&lt;/b&gt; choose a folder and start: every control cycle goes to samples.csv, with meta.json beside it. Experiments and cleanings record their own runs as well.&lt;/p&gt;</translation>
    </message>
    <message>
        <source>Left drag</source>
        <translation>Left drag</translation>
    </message>
    <message>
        <source>Orbits the view around its centre</source>
        <translation>Orbits the view around its centre</translation>
    </message>
    <message>
        <source>Right or middle drag</source>
        <translation>Right or middle drag</translation>
    </message>
    <message>
        <source>Pans the view</source>
        <translation>Pans the view</translation>
    </message>
    <message>
        <source>Wheel</source>
        <translation>Wheel</translation>
    </message>
    <message>
        <source>Zooms in and out</source>
        <translation>Zooms in and out</translation>
    </message>
    <message>
        <source>&lt;p&gt;The arm is drawn from the measured joints, the commanded arm as a translucent ghost, a target the console asks about in blue, and the external force as an arrow at the flange.&lt;/p&gt;</source>
        <translation>&lt;p&gt;The arm is drawn from the measured joints, the commanded arm as a translucent ghost, a target the console asks about in blue, and the external force as an arrow at the flange.&lt;/p&gt;</translation>
    </message>
    <message>
        <source>Close</source>
        <translation>Close</translation>
    </message>
    <message>
        <source>&amp;Help</source>
        <translation>&amp;Help</translation>
    </message>
    <message>
        <source>Operator &amp;guide</source>
        <translation>Operator &amp;guide</translation>
    </message>
    <message>
        <source>&amp;Keyboard shortcuts</source>
        <translation>&amp;Keyboard shortcuts</translation>
    </message>
    <message>
        <source>3D view: &amp;mouse controls</source>
        <translation>3D view: &amp;mouse controls</translation>
    </message>
    <message>
        <source>&amp;About Capek Console</source>
        <translation>&amp;About Capek Console</translation>
    </message>
    <message>
        <source>Ctrl+O</source>
        <translation>Ctrl+O</translation>
    </message>
    <message>
        <source>Open a recording to replay it</source>
        <translation>Open a recording to replay it</translation>
    </message>
    <message>
        <source>Ctrl+Q</source>
        <translation>Ctrl+Q</translation>
    </message>
    <message>
        <source>Quit (asks first while a recording, an experiment, a calibration or a cleaning runs)</source>
        <translation>Quit (asks first while a recording, an experiment, a calibration or a cleaning runs)</translation>
    </message>
    <message>
        <source>&lt;h3&gt;Experiments&lt;/h3&gt;&lt;p&gt;In &lt;b&gt;Experiments&lt;/b&gt; choose a pose or an experiment. Parameters are checked as you type (a red field is out of range). &lt;b&gt;Move…&lt;/b&gt; and &lt;b&gt;Run…&lt;/b&gt; ask first, naming the target pose, its joints and the duration, and show the target in blue in the 3D view. &lt;b&gt;Abort&lt;/b&gt; holds the arm; the results go to the output folder (report.md, summary.json, samples.csv).&lt;/p&gt;</source>
        <translation>&lt;h3&gt;Experiments&lt;/h3&gt;&lt;p&gt;In &lt;b&gt;Experiments&lt;/b&gt; choose a pose or an experiment. Parameters are checked as you type (a red field is out of range). &lt;b&gt;Move…&lt;/b&gt; and &lt;b&gt;Run…&lt;/b&gt; ask first, naming the target pose, its joints and the duration, and show the target in blue in the 3D view. &lt;b&gt;Abort&lt;/b&gt; holds the arm; the results go to the output folder (report.md, summary.json, samples.csv).&lt;/p&gt;</translation>
    </message>
    <message>
        <source>&lt;h3&gt;Cleaning&lt;/h3&gt;&lt;p&gt;In &lt;b&gt;Cleaning&lt;/b&gt;, &lt;b&gt;Preview&lt;/b&gt; plans the strokes over the shoe (nothing moves). Starting asks with the strokes, the time and the force; the brush runs while the arm presses the shoe. The coverage is drawn green (brushed) and red. After a stop, acknowledge it and the console asks whether to resume.&lt;/p&gt;</source>
        <translation>&lt;h3&gt;Cleaning&lt;/h3&gt;&lt;p&gt;In &lt;b&gt;Cleaning&lt;/b&gt;, &lt;b&gt;Preview&lt;/b&gt; plans the strokes over the shoe (nothing moves). Starting asks with the strokes, the time and the force; the brush runs while the arm presses the shoe. The coverage is drawn green (brushed) and red. After a stop, acknowledge it and the console asks whether to resume.&lt;/p&gt;</translation>
    </message>
</context>
<context>
    <name>capek::console::MainWindow</name>
    <message>
        <source>Capek Console — %1</source>
        <translation>Capek Console — %1</translation>
    </message>
    <message>
        <source>Main toolbar</source>
        <translation>Main toolbar</translation>
    </message>
    <message>
        <source>SOFTWARE STOP (Esc)</source>
        <translation>SOFTWARE STOP (Esc)</translation>
    </message>
    <message>
        <source>Software stop: the console latches a stop; this is not the hardware emergency stop</source>
        <translation>Software stop: the console latches a stop; this is not the hardware emergency stop</translation>
    </message>
    <message>
        <source>Acknowledge</source>
        <translation>Acknowledge</translation>
    </message>
    <message>
        <source>3D view</source>
        <translation>3D view</translation>
    </message>
    <message>
        <source>Recording</source>
        <translation>Recording</translation>
    </message>
    <message>
        <source>Open recording</source>
        <translation>Open recording</translation>
    </message>
    <message>
        <source>Sample records (*.csv);;All files (*)</source>
        <translation>Sample records (*.csv);;All files (*)</translation>
    </message>
    <message>
        <source>Safety</source>
        <translation>Safety</translation>
    </message>
    <message>
        <source>Stiffness</source>
        <translation>Stiffness</translation>
    </message>
    <message>
        <source>Experiments</source>
        <translation>Experiments</translation>
    </message>
    <message>
        <source>Cleaning</source>
        <translation>Cleaning</translation>
    </message>
    <message>
        <source>Brush</source>
        <translation>Brush</translation>
    </message>
    <message>
        <source>Connection</source>
        <translation>Connection</translation>
    </message>
    <message>
        <source>&amp;File</source>
        <translation>&amp;File</translation>
    </message>
    <message>
        <source>&amp;Open recording…</source>
        <translation>&amp;Open recording…</translation>
    </message>
    <message>
        <source>&amp;Quit</source>
        <translation>&amp;Quit</translation>
    </message>
    <message>
        <source>&amp;View</source>
        <translation>&amp;View</translation>
    </message>
    <message>
        <source>&amp;Language</source>
        <translation>&amp;Language</translation>
    </message>
    <message>
        <source>&amp;Settings</source>
        <translation>&amp;Settings</translation>
    </message>
    <message>
        <source>OpenGL plot series (from the next start)</source>
        <translation>OpenGL plot series (from the next start)</translation>
    </message>
    <message>
        <source>Check connection…</source>
        <translation>Check connection…</translation>
    </message>
    <message>
        <source>Over FRI only (--robot): a monitor-only check of the robot and its link</source>
        <translation>Over FRI only (--robot): a monitor-only check of the robot and its link</translation>
    </message>
    <message>
        <source>A monitor-only check of the robot and its link before anything moves (nothing moves)</source>
        <translation>A monitor-only check of the robot and its link before anything moves (nothing moves)</translation>
    </message>
    <message>
        <source>Calibrate tool…</source>
        <translation>Calibrate tool…</translation>
    </message>
    <message>
        <source>Measure the tool's mass, centre of mass and offsets (the arm moves, after confirmation)</source>
        <translation>Measure the tool's mass, centre of mass and offsets (the arm moves, after confirmation)</translation>
    </message>
    <message>
        <source>Settings %1</source>
        <translation>Settings %1</translation>
    </message>
    <message>
        <source>Session t = %1 s</source>
        <translation>Session t = %1 s</translation>
    </message>
    <message>
        <source>The console session's clock; a console recording's t_s column is the same clock</source>
        <translation>The console session's clock; a console recording's t_s column is the same clock</translation>
    </message>
    <message>
        <source>● REC %1</source>
        <translation>● REC %1</translation>
    </message>
    <message>
        <source>the recording to %1 is stopped</source>
        <translation>the recording to %1 is stopped</translation>
    </message>
    <message>
        <source>the experiment is aborted</source>
        <translation>the experiment is aborted</translation>
    </message>
    <message>
        <source>the tool calibration is aborted</source>
        <translation>the tool calibration is aborted</translation>
    </message>
    <message>
        <source>the shoe cleaning is aborted</source>
        <translation>the shoe cleaning is aborted</translation>
    </message>
    <message>
        <source>Quit Capek Console?</source>
        <translation>Quit Capek Console?</translation>
    </message>
    <message>
        <source>Quitting now: %1. The arm holds where it is when the console ends.

Quit anyway?</source>
        <translation>Quitting now: %1. The arm holds where it is when the console ends.

Quit anyway?</translation>
    </message>
</context>
<context>
    <name>capek::console::PlotPanel</name>
    <message>
        <source>Window</source>
        <translation>Window</translation>
    </message>
    <message>
        <source>Resume</source>
        <translation>Resume</translation>
    </message>
    <message>
        <source>Pause</source>
        <translation>Pause</translation>
    </message>
    <message>
        <source>PAUSED — the plots stand still at t = %1 s while the robot runs on; Resume follows it live</source>
        <translation>PAUSED — the plots stand still at t = %1 s while the robot runs on; Resume follows it live</translation>
    </message>
    <message>
        <source>Scroll back</source>
        <translation>Scroll back</translation>
    </message>
    <message>
        <source>How many seconds the plots show</source>
        <translation>How many seconds the plots show</translation>
    </message>
    <message>
        <source>Freezes the plots (control and recording go on); then scroll back</source>
        <translation>Freezes the plots (control and recording go on); then scroll back</translation>
    </message>
    <message>
        <source>Back in time while paused, in 0.1 s steps</source>
        <translation>Back in time while paused, in 0.1 s steps</translation>
    </message>
    <message>
        <source>Wrench at the flange (tool-compensated) [N, Nm]</source>
        <translation>Wrench at the flange (tool-compensated) [N, Nm]</translation>
    </message>
    <message>
        <source>External joint torques τ_ext [Nm]</source>
        <translation>External joint torques τ_ext [Nm]</translation>
    </message>
    <message>
        <source>Joint positions [°]</source>
        <translation>Joint positions [°]</translation>
    </message>
    <message>
        <source>Deflection x_d (light) and p − r (dark) [mm]</source>
        <translation>Deflection x_d (light) and p − r (dark) [mm]</translation>
    </message>
    <message>
        <source>Wrench</source>
        <translation>Wrench</translation>
    </message>
    <message>
        <source>τ_ext</source>
        <translation>τ_ext</translation>
    </message>
    <message>
        <source>Deflection</source>
        <translation>Deflection</translation>
    </message>
    <message>
        <source>Joints</source>
        <translation>Joints</translation>
    </message>
    <message>
        <source>time [s]</source>
        <translation>time [s]</translation>
    </message>
    <message>
        <source>The curves this plot shows</source>
        <translation>The curves this plot shows</translation>
    </message>
</context>
<context>
    <name>capek::console::RecordingPanel</name>
    <message>
        <source>Recording folder</source>
        <translation>Recording folder</translation>
    </message>
    <message>
        <source>Recording (CSV + meta.json)</source>
        <translation>Recording (CSV + meta.json)</translation>
    </message>
    <message>
        <source>Folder</source>
        <translation>Folder</translation>
    </message>
    <message>
        <source>Browse…</source>
        <translation>Browse…</translation>
    </message>
    <message>
        <source>Each recording goes into a new subfolder of this one</source>
        <translation>Each recording goes into a new subfolder of this one</translation>
    </message>
    <message>
        <source>Choose the folder</source>
        <translation>Choose the folder</translation>
    </message>
    <message>
        <source>Every sample into samples.csv, the run's settings into meta.json</source>
        <translation>Every sample into samples.csv, the run's settings into meta.json</translation>
    </message>
    <message>
        <source>Samples the recorder could not keep; anything but 0 means a gap in the file</source>
        <translation>Samples the recorder could not keep; anything but 0 means a gap in the file</translation>
    </message>
    <message>
        <source>Stop recording</source>
        <translation>Stop recording</translation>
    </message>
    <message>
        <source>Start recording</source>
        <translation>Start recording</translation>
    </message>
    <message>
        <source>Recording to %1</source>
        <translation>Recording to %1</translation>
    </message>
    <message>
        <source>Not recording</source>
        <translation>Not recording</translation>
    </message>
    <message>
        <source>Last recording: %1</source>
        <translation>Last recording: %1</translation>
    </message>
    <message>
        <source>Samples: %1</source>
        <translation>Samples: %1</translation>
    </message>
    <message>
        <source>Drops: %1</source>
        <translation>Drops: %1</translation>
    </message>
    <message>
        <source>File size: %1</source>
        <translation>File size: %1</translation>
    </message>
</context>
<context>
    <name>capek::console::ReplayPlots</name>
    <message>
        <source>Wrench at the flange (raw, no controller columns) [N, Nm]</source>
        <translation>Wrench at the flange (raw, no controller columns) [N, Nm]</translation>
    </message>
    <message>
        <source>Wrench at the flange (tool-compensated) [N, Nm]</source>
        <translation>Wrench at the flange (tool-compensated) [N, Nm]</translation>
    </message>
    <message>
        <source>External joint torques τ_ext [Nm]</source>
        <translation>External joint torques τ_ext [Nm]</translation>
    </message>
    <message>
        <source>Deflection x_d (light) and p − r (dark) [mm]</source>
        <translation>Deflection x_d (light) and p − r (dark) [mm]</translation>
    </message>
    <message>
        <source>Joint positions [°]</source>
        <translation>Joint positions [°]</translation>
    </message>
    <message>
        <source>time [s]</source>
        <translation>time [s]</translation>
    </message>
</context>
<context>
    <name>capek::console::ReplayWindow</name>
    <message>
        <source>Replay — %1</source>
        <translation>Replay — %1</translation>
    </message>
    <message>
        <source>Opening %1…</source>
        <translation>Opening %1…</translation>
    </message>
    <message>
        <source>Not opened: %1 has no rows</source>
        <translation>Not opened: %1 has no rows</translation>
    </message>
    <message>
        <source>Not opened: %1</source>
        <translation>Not opened: %1</translation>
    </message>
    <message>
        <source>Opened up to the last good line (%1 rows kept): %2</source>
        <translation>Opened up to the last good line (%1 rows kept): %2</translation>
    </message>
    <message>
        <source>The last line was cut off and is left out: %1</source>
        <translation>The last line was cut off and is left out: %1</translation>
    </message>
    <message>
        <source>Second recording not opened: %1</source>
        <translation>Second recording not opened: %1</translation>
    </message>
    <message>
        <source>Second recording opened up to the last good line: %1</source>
        <translation>Second recording opened up to the last good line: %1</translation>
    </message>
    <message>
        <source>(a recording lacks this mark: at t = 0)</source>
        <translation>(a recording lacks this mark: at t = 0)</translation>
    </message>
    <message>
        <source>second: %1, shifted %2 s %3</source>
        <translation>second: %1, shifted %2 s %3</translation>
    </message>
    <message>
        <source>t = %1 s / %2 s</source>
        <translation>t = %1 s / %2 s</translation>
    </message>
    <message>
        <source>row %1</source>
        <translation>row %1</translation>
    </message>
    <message>
        <source>brush on</source>
        <translation>brush on</translation>
    </message>
    <message>
        <source>brush off</source>
        <translation>brush off</translation>
    </message>
    <message>
        <source>E-STOP</source>
        <translation>E-STOP</translation>
    </message>
    <message>
        <source>fault %1</source>
        <translation>fault %1</translation>
    </message>
    <message>
        <source>no fault</source>
        <translation>no fault</translation>
    </message>
    <message>
        <source>nothing to export</source>
        <translation>nothing to export</translation>
    </message>
    <message>
        <source>cannot write %1</source>
        <translation>cannot write %1</translation>
    </message>
    <message>
        <source>Second recording</source>
        <translation>Second recording</translation>
    </message>
    <message>
        <source>Sample records (*.csv);;All files (*)</source>
        <translation>Sample records (*.csv);;All files (*)</translation>
    </message>
    <message>
        <source>Export the visible range as PNG</source>
        <translation>Export the visible range as PNG</translation>
    </message>
    <message>
        <source>PNG images (*.png)</source>
        <translation>PNG images (*.png)</translation>
    </message>
    <message>
        <source>Saved %1</source>
        <translation>Saved %1</translation>
    </message>
    <message>
        <source>Not saved: %1</source>
        <translation>Not saved: %1</translation>
    </message>
    <message>
        <source>Export the visible range as CSV</source>
        <translation>Export the visible range as CSV</translation>
    </message>
    <message>
        <source>Sample records (*.csv)</source>
        <translation>Sample records (*.csv)</translation>
    </message>
    <message>
        <source>Saved %1 rows to %2</source>
        <translation>Saved %1 rows to %2</translation>
    </message>
    <message>
        <source>Pause</source>
        <translation>Pause</translation>
    </message>
    <message>
        <source>Play</source>
        <translation>Play</translation>
    </message>
    <message>
        <source>Speed</source>
        <translation>Speed</translation>
    </message>
    <message>
        <source>Window</source>
        <translation>Window</translation>
    </message>
    <message>
        <source>whole</source>
        <translation>whole</translation>
    </message>
    <message>
        <source>Second recording…</source>
        <translation>Second recording…</translation>
    </message>
    <message>
        <source>aligned</source>
        <translation>aligned</translation>
    </message>
    <message>
        <source>at t = 0</source>
        <translation>at t = 0</translation>
    </message>
    <message>
        <source>at brush on</source>
        <translation>at brush on</translation>
    </message>
    <message>
        <source>at the first fault</source>
        <translation>at the first fault</translation>
    </message>
    <message>
        <source>at the first e-stop</source>
        <translation>at the first e-stop</translation>
    </message>
    <message>
        <source>3D view (replay)</source>
        <translation>3D view (replay)</translation>
    </message>
    <message>
        <source>Recording</source>
        <translation>Recording</translation>
    </message>
    <message>
        <source>Report</source>
        <translation>Report</translation>
    </message>
    <message>
        <source>&amp;File</source>
        <translation>&amp;File</translation>
    </message>
    <message>
        <source>Open a second recording…</source>
        <translation>Open a second recording…</translation>
    </message>
    <message>
        <source>Export the visible range as PNG…</source>
        <translation>Export the visible range as PNG…</translation>
    </message>
    <message>
        <source>Export the visible range as CSV…</source>
        <translation>Export the visible range as CSV…</translation>
    </message>
    <message>
        <source>&amp;Close</source>
        <translation>&amp;Close</translation>
    </message>
</context>
<context>
    <name>capek::console::SafetyPanel</name>
    <message>
        <source>Safety state</source>
        <translation>Safety state</translation>
    </message>
    <message>
        <source>smartPAD e-stop</source>
        <translation>smartPAD e-stop</translation>
    </message>
    <message>
        <source>External e-stop, channel A (signals 1, 2)</source>
        <translation>External e-stop, channel A (signals 1, 2)</translation>
    </message>
    <message>
        <source>External e-stop, channel B (signals 10, 11)</source>
        <translation>External e-stop, channel B (signals 10, 11)</translation>
    </message>
    <message>
        <source>Partner robot circuit</source>
        <translation>Partner robot circuit</translation>
    </message>
    <message>
        <source>Robot safety state</source>
        <translation>Robot safety state</translation>
    </message>
    <message>
        <source>Operation mode</source>
        <translation>Operation mode</translation>
    </message>
    <message>
        <source>Drives (A1…A7)</source>
        <translation>Drives (A1…A7)</translation>
    </message>
    <message>
        <source>Link session</source>
        <translation>Link session</translation>
    </message>
    <message>
        <source>Link quality</source>
        <translation>Link quality</translation>
    </message>
    <message>
        <source>Supervisor (latched)</source>
        <translation>Supervisor (latched)</translation>
    </message>
    <message>
        <source>Stop causes now</source>
        <translation>Stop causes now</translation>
    </message>
    <message>
        <source>Simulated cell: hardware inputs</source>
        <translation>Simulated cell: hardware inputs</translation>
    </message>
    <message>
        <source>Simulated cell: hardware inputs (not available over FRI)</source>
        <translation>Simulated cell: hardware inputs (not available over FRI)</translation>
    </message>
    <message>
        <source>Press smartPAD e-stop</source>
        <translation>Press smartPAD e-stop</translation>
    </message>
    <message>
        <source>Open external channel A</source>
        <translation>Open external channel A</translation>
    </message>
    <message>
        <source>Open external channel B</source>
        <translation>Open external channel B</translation>
    </message>
    <message>
        <source>Press partner's e-stop</source>
        <translation>Press partner's e-stop</translation>
    </message>
    <message>
        <source>Jumper plug fitted (robots apart)</source>
        <translation>Jumper plug fitted (robots apart)</translation>
    </message>
    <message>
        <source>The stop's first cause, kept until Acknowledge</source>
        <translation>The stop's first cause, kept until Acknowledge</translation>
    </message>
    <message>
        <source>What still stops the arm: Acknowledge succeeds once this is none</source>
        <translation>What still stops the arm: Acknowledge succeeds once this is none</translation>
    </message>
    <message>
        <source>As if the smartPAD's emergency stop were pressed</source>
        <translation>As if the smartPAD's emergency stop were pressed</translation>
    </message>
    <message>
        <source>As if the external e-stop's first circuit were open</source>
        <translation>As if the external e-stop's first circuit were open</translation>
    </message>
    <message>
        <source>As if the external e-stop's second circuit were open</source>
        <translation>As if the external e-stop's second circuit were open</translation>
    </message>
    <message>
        <source>As if the partner robot's emergency stop were pressed</source>
        <translation>As if the partner robot's emergency stop were pressed</translation>
    </message>
    <message>
        <source>Without the plug and without the cross-link the partner circuit is open</source>
        <translation>Without the plug and without the cross-link the partner circuit is open</translation>
    </message>
    <message>
        <source>The I/O box's signals as the robot reports them, live</source>
        <translation>The I/O box's signals as the robot reports them, live</translation>
    </message>
    <message>
        <source>I/O box (40 signals)</source>
        <translation>I/O box (40 signals)</translation>
    </message>
    <message>
        <source>No.</source>
        <translation>No.</translation>
    </message>
    <message>
        <source>Signal</source>
        <translation>Signal</translation>
    </message>
    <message>
        <source>Value</source>
        <translation>Value</translation>
    </message>
    <message>
        <source>PRESSED</source>
        <translation>PRESSED</translation>
    </message>
    <message>
        <source>released</source>
        <translation>released</translation>
    </message>
    <message>
        <source>OPEN (stop)</source>
        <translation>OPEN (stop)</translation>
    </message>
    <message>
        <source>closed</source>
        <translation>closed</translation>
    </message>
    <message>
        <source>jumper plug</source>
        <translation>jumper plug</translation>
    </message>
    <message>
        <source>cross-link</source>
        <translation>cross-link</translation>
    </message>
    <message>
        <source>all %1</source>
        <translation>all %1</translation>
    </message>
    <message>
        <source>none</source>
        <translation>none</translation>
    </message>
</context>
<context>
    <name>capek::console::SettingsEditor</name>
    <message>
        <source>Load controller settings</source>
        <translation>Load controller settings</translation>
    </message>
    <message>
        <source>YAML (*.yaml *.yml);;All files (*)</source>
        <translation>YAML (*.yaml *.yml);;All files (*)</translation>
    </message>
    <message>
        <source>Save controller settings</source>
        <translation>Save controller settings</translation>
    </message>
    <message>
        <source>YAML (*.yaml *.yml)</source>
        <translation>YAML (*.yaml *.yml)</translation>
    </message>
    <message>
        <source>Compliance controller</source>
        <translation>Compliance controller</translation>
    </message>
    <message>
        <source>Mode</source>
        <translation>Mode</translation>
    </message>
    <message>
        <source>thesis (joint P regulator)</source>
        <translation>thesis (joint P regulator)</translation>
    </message>
    <message>
        <source>robust (Cartesian admittance)</source>
        <translation>robust (Cartesian admittance)</translation>
    </message>
    <message>
        <source>Stiffness K (x y z | rx ry rz)</source>
        <translation>Stiffness K (x y z | rx ry rz)</translation>
    </message>
    <message>
        <source>Joint gains K_p (A1…A7)</source>
        <translation>Joint gains K_p (A1…A7)</translation>
    </message>
    <message>
        <source>Virtual mass M (robust mode)</source>
        <translation>Virtual mass M (robust mode)</translation>
    </message>
    <message>
        <source>Damping ratio ζ (robust mode)</source>
        <translation>Damping ratio ζ (robust mode)</translation>
    </message>
    <message>
        <source>Force reference F_ref</source>
        <translation>Force reference F_ref</translation>
    </message>
    <message>
        <source>N/m | Nm/rad</source>
        <translation>N/m | Nm/rad</translation>
    </message>
    <message>
        <source>1</source>
        <translation>1</translation>
    </message>
    <message>
        <source>kg | kg·m²</source>
        <translation>kg | kg·m²</translation>
    </message>
    <message>
        <source>N | Nm</source>
        <translation>N | Nm</translation>
    </message>
    <message>
        <source>thesis: the thesis's joint P regulator; robust: the Cartesian admittance, stable at any stiffness</source>
        <translation>thesis: the thesis's joint P regulator; robust: the Cartesian admittance, stable at any stiffness</translation>
    </message>
    <message>
        <source>Send these settings to the control loop, which takes them at its next cycle</source>
        <translation>Send these settings to the control loop, which takes them at its next cycle</translation>
    </message>
    <message>
        <source>Back to the settings the loop runs with</source>
        <translation>Back to the settings the loop runs with</translation>
    </message>
    <message>
        <source>Read settings from a YAML file into the editor; nothing is applied until Apply</source>
        <translation>Read settings from a YAML file into the editor; nothing is applied until Apply</translation>
    </message>
    <message>
        <source>Write the editor's settings to a YAML file</source>
        <translation>Write the editor's settings to a YAML file</translation>
    </message>
    <message>
        <source>Apply</source>
        <translation>Apply</translation>
    </message>
    <message>
        <source>Revert</source>
        <translation>Revert</translation>
    </message>
    <message>
        <source>Load…</source>
        <translation>Load…</translation>
    </message>
    <message>
        <source>Save…</source>
        <translation>Save…</translation>
    </message>
    <message>
        <source>Last used: %1</source>
        <translation>Last used: %1</translation>
    </message>
    <message>
        <source>Load</source>
        <translation>Load</translation>
    </message>
    <message>
        <source>Load it into the editor; the loop keeps its settings until Apply</source>
        <translation>Load it into the editor; the loop keeps its settings until Apply</translation>
    </message>
    <message>
        <source>Dismiss</source>
        <translation>Dismiss</translation>
    </message>
    <message>
        <source>Applied at t = %1 s</source>
        <translation>Applied at t = %1 s</translation>
    </message>
    <message>
        <source>stiffness %1</source>
        <translation>stiffness %1</translation>
    </message>
    <message>
        <source>joint gain K_p A%1</source>
        <translation>joint gain K_p A%1</translation>
    </message>
    <message>
        <source>virtual mass %1</source>
        <translation>virtual mass %1</translation>
    </message>
    <message>
        <source>damping ratio %1</source>
        <translation>damping ratio %1</translation>
    </message>
    <message>
        <source>force reference %1</source>
        <translation>force reference %1</translation>
    </message>
    <message>
        <source>How hard the tool resists being pushed on this axis (robust mode): lower is softer</source>
        <translation>How hard the tool resists being pushed on this axis (robust mode): lower is softer</translation>
    </message>
    <message>
        <source>The joint's position gain in the thesis's regulator (thesis mode): higher follows the force faster</source>
        <translation>The joint's position gain in the thesis's regulator (thesis mode): higher follows the force faster</translation>
    </message>
    <message>
        <source>The admittance's virtual mass on this axis (robust mode): lower reacts faster</source>
        <translation>The admittance's virtual mass on this axis (robust mode): lower reacts faster</translation>
    </message>
    <message>
        <source>The damping ratio on this axis (robust mode): 1 settles without overshoot</source>
        <translation>The damping ratio on this axis (robust mode): 1 settles without overshoot</translation>
    </message>
    <message>
        <source>The force or torque the tool is held at on this axis</source>
        <translation>The force or torque the tool is held at on this axis</translation>
    </message>
    <message>
        <source>Nm/rad</source>
        <translation>Nm/rad</translation>
    </message>
    <message>
        <source>N/m</source>
        <translation>N/m</translation>
    </message>
    <message>
        <source>kg·m²</source>
        <translation>kg·m²</translation>
    </message>
    <message>
        <source>kg</source>
        <translation>kg</translation>
    </message>
    <message>
        <source>Nm</source>
        <translation>Nm</translation>
    </message>
    <message>
        <source>N</source>
        <translation>N</translation>
    </message>
    <message>
        <source>%1: must be a finite number</source>
        <translation>%1: must be a finite number</translation>
    </message>
    <message>
        <source>%1: %2 is above the maximum %3</source>
        <translation>%1: %2 is above the maximum %3</translation>
    </message>
    <message>
        <source>%1: %2 is below the minimum %3</source>
        <translation>%1: %2 is below the minimum %3</translation>
    </message>
    <message>
        <source>%1: '%2' is not a number</source>
        <translation>%1: '%2' is not a number</translation>
    </message>
    <message>
        <source>Problems (%1): fix them to apply</source>
        <translation>Problems (%1): fix them to apply</translation>
    </message>
    <message>
        <source>Not applied</source>
        <translation>Not applied</translation>
    </message>
    <message>
        <source>Applying…</source>
        <translation>Applying…</translation>
    </message>
    <message>
        <source>Active settings: %1 — edited: %2 (not applied)</source>
        <translation>Active settings: %1 — edited: %2 (not applied)</translation>
    </message>
    <message>
        <source>Active settings: %1</source>
        <translation>Active settings: %1</translation>
    </message>
    <message>
        <source>the edited settings are not valid: %1</source>
        <translation>the edited settings are not valid: %1</translation>
    </message>
</context>
<context>
    <name>capek::console::StopBanner</name>
    <message>
        <source>Acknowledge</source>
        <translation>Acknowledge</translation>
    </message>
    <message>
        <source>Clears a latched stop once its cause is gone (resets the cabinet first)</source>
        <translation>Clears a latched stop once its cause is gone (resets the cabinet first)</translation>
    </message>
    <message>
        <source>Datagrams refused: %1</source>
        <translation>Datagrams refused: %1</translation>
    </message>
    <message>
        <source>WAITING for the robot's FRI session</source>
        <translation>WAITING for the robot's FRI session</translation>
    </message>
    <message>
        <source>T1: the flange at most %1 mm/s</source>
        <translation>T1: the flange at most %1 mm/s</translation>
    </message>
    <message>
        <source>REFUSED: the robot's FRI period is %1 ms, at which the console's settings are not valid</source>
        <translation>REFUSED: the robot's FRI period is %1 ms, at which the console's settings are not valid</translation>
    </message>
    <message>
        <source>Nothing is commanded: the robot is answered with its own position. %1. Change the settings, or the FRI application's send period, and start it again.</source>
        <translation>Nothing is commanded: the robot is answered with its own position. %1. Change the settings, or the FRI application's send period, and start it again.</translation>
    </message>
    <message>
        <source>Start the FRI application on the smartPAD; nothing moves until it is commanding</source>
        <translation>Start the FRI application on the smartPAD; nothing moves until it is commanding</translation>
    </message>
    <message>
        <source>WAITING FOR CONFIRMATION: %1</source>
        <translation>WAITING FOR CONFIRMATION: %1</translation>
    </message>
    <message>
        <source>Nothing new starts until you answer the question; what runs goes on meanwhile</source>
        <translation>Nothing new starts until you answer the question; what runs goes on meanwhile</translation>
    </message>
    <message>
        <source>STOPPED: %1</source>
        <translation>STOPPED: %1</translation>
    </message>
    <message>
        <source>No cause remains: Acknowledge lets motion resume</source>
        <translation>No cause remains: Acknowledge lets motion resume</translation>
    </message>
    <message>
        <source>Acknowledge refused: %1</source>
        <translation>Acknowledge refused: %1</translation>
    </message>
    <message>
        <source>Present now: %1</source>
        <translation>Present now: %1</translation>
    </message>
    <message>
        <source>the simulated cabinet's stop, which Acknowledge resets first</source>
        <translation>the simulated cabinet's stop, which Acknowledge resets first</translation>
    </message>
    <message>
        <source>Latched at %1 s: %2</source>
        <translation>Latched at %1 s: %2</translation>
    </message>
    <message>
        <source>Latched: %1</source>
        <translation>Latched: %1</translation>
    </message>
    <message>
        <source>RUNNING — shoe cleaning in progress</source>
        <translation>RUNNING — shoe cleaning in progress</translation>
    </message>
    <message>
        <source>Software stop (Esc) stops it; after the Acknowledge you are asked whether to resume</source>
        <translation>Software stop (Esc) stops it; after the Acknowledge you are asked whether to resume</translation>
    </message>
    <message>
        <source>RUNNING — experiment in progress</source>
        <translation>RUNNING — experiment in progress</translation>
    </message>
    <message>
        <source>Software stop (Esc) aborts it</source>
        <translation>Software stop (Esc) aborts it</translation>
    </message>
    <message>
        <source>RUNNING — tool calibration in progress</source>
        <translation>RUNNING — tool calibration in progress</translation>
    </message>
    <message>
        <source>RUNNING — moving to %1, %2 s left</source>
        <translation>RUNNING — moving to %1, %2 s left</translation>
    </message>
    <message>
        <source>Software stop (Esc) stops the arm where it is</source>
        <translation>Software stop (Esc) stops the arm where it is</translation>
    </message>
    <message>
        <source>A question is open: %1</source>
        <translation>A question is open: %1</translation>
    </message>
    <message>
        <source>RUNNING — motion allowed</source>
        <translation>RUNNING — motion allowed</translation>
    </message>
    <message>
        <source>No stop latched</source>
        <translation>No stop latched</translation>
    </message>
    <message>
        <source>smartPAD e-stop pressed</source>
        <translation>smartPAD e-stop pressed</translation>
    </message>
    <message>
        <source>external e-stop open</source>
        <translation>external e-stop open</translation>
    </message>
    <message>
        <source>partner circuit open</source>
        <translation>partner circuit open</translation>
    </message>
    <message>
        <source>cabinet: %1</source>
        <translation>cabinet: %1</translation>
    </message>
    <message>
        <source>Hardware e-stops: all released</source>
        <translation>Hardware e-stops: all released</translation>
    </message>
    <message>
        <source>Hardware: %1</source>
        <translation>Hardware: %1</translation>
    </message>
    <message>
        <source>● Recording to %1 — %2, %3 samples, %4 dropped</source>
        <translation>● Recording to %1 — %2, %3 samples, %4 dropped</translation>
    </message>
    <message>
        <source>RUNNING — planning the shoe's strokes (nothing moves yet)</source>
        <translation>RUNNING — planning the shoe's strokes (nothing moves yet)</translation>
    </message>
    <message>
        <source>The cleaning asks before anything moves; Software stop (Esc) stops it</source>
        <translation>The cleaning asks before anything moves; Software stop (Esc) stops it</translation>
    </message>
</context>
<context>
    <name>capek::console::TimingPanel</name>
    <message>
        <source>Connection and timing</source>
        <translation>Connection and timing</translation>
    </message>
    <message>
        <source>The time the console takes for one cycle: control and publishing</source>
        <translation>The time the console takes for one cycle: control and publishing</translation>
    </message>
    <message>
        <source>How far the interval between two states is from the period</source>
        <translation>How far the interval between two states is from the period</translation>
    </message>
    <message>
        <source>From a datagram's arrival to the reply sent</source>
        <translation>From a datagram's arrival to the reply sent</translation>
    </message>
    <message>
        <source>The display's own copy: its drops affect neither control nor recording</source>
        <translation>The display's own copy: its drops affect neither control nor recording</translation>
    </message>
    <message>
        <source>simulated cell, paced to the wall clock</source>
        <translation>simulated cell, paced to the wall clock</translation>
    </message>
    <message>
        <source>simulated cell, as fast as it runs</source>
        <translation>simulated cell, as fast as it runs</translation>
    </message>
    <message>
        <source>Connected to: %1 (%2)</source>
        <translation>Connected to: %1 (%2)</translation>
    </message>
    <message>
        <source>Period: %1 ms</source>
        <translation>Period: %1 ms</translation>
    </message>
    <message>
        <source>Period: %1 ms (the robot's FRI period, followed)</source>
        <translation>Period: %1 ms (the robot's FRI period, followed)</translation>
    </message>
    <message>
        <source>Cycle cost: median %1 µs, p99 %2 µs</source>
        <translation>Cycle cost: median %1 µs, p99 %2 µs</translation>
    </message>
    <message>
        <source>Cycle jitter: median %1 µs, p99 %2 µs</source>
        <translation>Cycle jitter: median %1 µs, p99 %2 µs</translation>
    </message>
    <message>
        <source>Session: %1, quality %2</source>
        <translation>Session: %1, quality %2</translation>
    </message>
    <message>
        <source>Session: none — waiting for the robot (%1 lost so far)</source>
        <translation>Session: none — waiting for the robot (%1 lost so far)</translation>
    </message>
    <message>
        <source>Reply latency: p50 %1 µs, p99.9 %2 µs (%3 replies, %4 late, %5 dropped)</source>
        <translation>Reply latency: p50 %1 µs, p99.9 %2 µs (%3 replies, %4 late, %5 dropped)</translation>
    </message>
    <message>
        <source>Reply latency: — (no reply yet)</source>
        <translation>Reply latency: — (no reply yet)</translation>
    </message>
    <message>
        <source>Session: embedded, always commanding</source>
        <translation>Session: embedded, always commanding</translation>
    </message>
    <message>
        <source>Link latency: — (embedded simulation, no network)</source>
        <translation>Link latency: — (embedded simulation, no network)</translation>
    </message>
    <message>
        <source>GUI: drains every %1 ms, %2 samples dropped by the GUI ring</source>
        <translation>GUI: drains every %1 ms, %2 samples dropped by the GUI ring</translation>
    </message>
</context>
<context>
    <name>check</name>
    <message>
        <source>+%1</source>
        <translation>+%1</translation>
    </message>
    <message>
        <source>%1: terminals %2, named circuit %3</source>
        <translation>%1: terminals %2, named circuit %3</translation>
    </message>
    <message>
        <source>external A</source>
        <translation>external A</translation>
    </message>
    <message>
        <source>external B</source>
        <translation>external B</translation>
    </message>
    <message>
        <source>partner</source>
        <translation>partner</translation>
    </message>
    <message>
        <source>open</source>
        <translation>open</translation>
    </message>
    <message>
        <source>closed</source>
        <translation>closed</translation>
    </message>
    <message>
        <source>active</source>
        <translation>active</translation>
    </message>
    <message>
        <source>inactive</source>
        <translation>inactive</translation>
    </message>
    <message>
        <source>no monitoring message</source>
        <translation>no monitoring message</translation>
    </message>
    <message>
        <source>the controller sent nothing</source>
        <translation>the controller sent nothing</translation>
    </message>
    <message>
        <source>sendPeriod not reported</source>
        <translation>sendPeriod not reported</translation>
    </message>
    <message>
        <source>the controller's messages carry no sendPeriod</source>
        <translation>the controller's messages carry no sendPeriod</translation>
    </message>
    <message>
        <source>sendPeriod %1 ms × receiveMultiplier %2 = %3 ms (the controller settings' period: %4 ms)</source>
        <translation>sendPeriod %1 ms × receiveMultiplier %2 = %3 ms (the controller settings' period: %4 ms)</translation>
    </message>
    <message>
        <source>%1: a commanding session would be refused</source>
        <translation>%1: a commanding session would be refused</translation>
    </message>
    <message>
        <source>the loop runs at the session's period</source>
        <translation>the loop runs at the session's period</translation>
    </message>
    <message>
        <source>the loop follows the session's period (its settings say %1 ms; the filters are sized for the session's)</source>
        <translation>the loop follows the session's period (its settings say %1 ms; the filters are sized for the session's)</translation>
    </message>
    <message>
        <source>EXCELLENT %1 %, GOOD %2 %, FAIR %3 %, POOR %4 % of %5 states; last %6</source>
        <translation>EXCELLENT %1 %, GOOD %2 %, FAIR %3 %, POOR %4 % of %5 states; last %6</translation>
    </message>
    <message>
        <source>the session ended after %1 s: %2</source>
        <translation>the session ended after %1 s: %2</translation>
    </message>
    <message>
        <source>the quality never reached GOOD: the controller would not allow commanding</source>
        <translation>the quality never reached GOOD: the controller would not allow commanding</translation>
    </message>
    <message>
        <source>reached GOOD after %1 s, then fell below it in %2 states (a commanding session stops on it)</source>
        <translation>reached GOOD after %1 s, then fell below it in %2 states (a commanding session stops on it)</translation>
    </message>
    <message>
        <source>GOOD or better from %1 s on (the controller's own ramp-up before it)</source>
        <translation>GOOD or better from %1 s on (the controller's own ramp-up before it)</translation>
    </message>
    <message>
        <source>≥ %1</source>
        <translation>≥ %1</translation>
    </message>
    <message>
        <source>p50 %1 µs, p99.9 %2 µs; %3 late replies (the hold sent instead), %4 periods missed (lost, or held by the link while the check was late); %5 answered of %6 received</source>
        <translation>p50 %1 µs, p99.9 %2 µs; %3 late replies (the hold sent instead), %4 periods missed (lost, or held by the link while the check was late); %5 answered of %6 received</translation>
    </message>
    <message>
        <source>periods were missed or replies slow (p99.9 limit %1 µs: %2 % of the period)</source>
        <translation>periods were missed or replies slow (p99.9 limit %1 µs: %2 % of the period)</translation>
    </message>
    <message>
        <source>no period missed; p99.9 below %1 % of the period (%2 µs)</source>
        <translation>no period missed; p99.9 below %1 % of the period (%2 µs)</translation>
    </message>
    <message>
        <source>%1; measured joints moved at most %2° over %3 s</source>
        <translation>%1; measured joints moved at most %2° over %3 s</translation>
    </message>
    <message>
        <source>The application entered commanding at %1 s: the check answered with the held position (the interpolator's pose), an overlay of zero.</source>
        <translation>The application entered commanding at %1 s: the check answered with the held position (the interpolator's pose), an overlay of zero.</translation>
    </message>
    <message>
        <source>Monitoring only: the check sent the monitoring reply.</source>
        <translation>Monitoring only: the check sent the monitoring reply.</translation>
    </message>
    <message>
        <source>%1 The robot moved more than %2° (its own application moved it): the figures at rest are not judged</source>
        <translation>%1 The robot moved more than %2° (its own application moved it): the figures at rest are not judged</translation>
    </message>
    <message>
        <source>%1 The robot stood still</source>
        <translation>%1 The robot stood still</translation>
    </message>
    <message>
        <source>%1 during the run</source>
        <translation>%1 during the run</translation>
    </message>
    <message>
        <source>the robot reported a safety stop</source>
        <translation>the robot reported a safety stop</translation>
    </message>
    <message>
        <source>the controller's messages did not carry the safety state</source>
        <translation>the controller's messages did not carry the safety state</translation>
    </message>
    <message>
        <source>normal operation throughout</source>
        <translation>normal operation throughout</translation>
    </message>
    <message>
        <source>the controller's messages did not carry the operation mode</source>
        <translation>the controller's messages did not carry the operation mode</translation>
    </message>
    <message>
        <source>the operation mode changed during the check</source>
        <translation>the operation mode changed during the check</translation>
    </message>
    <message>
        <source>T1: the controller limits the speed to 250 mm/s and the enabling switch must be held; the cell's runs are made for AUT</source>
        <translation>T1: the controller limits the speed to 250 mm/s and the enabling switch must be held; the cell's runs are made for AUT</translation>
    </message>
    <message>
        <source>T2: test mode at full speed with the enabling switch held; the cell's runs are made for AUT</source>
        <translation>T2: test mode at full speed with the enabling switch held; the cell's runs are made for AUT</translation>
    </message>
    <message>
        <source>automatic: the cell's runs are made for it</source>
        <translation>automatic: the cell's runs are made for it</translation>
    </message>
    <message>
        <source>the controller's messages did not carry the seven drive states</source>
        <translation>the controller's messages did not carry the seven drive states</translation>
    </message>
    <message>
        <source>a drive was not ACTIVE during the check: nothing can move</source>
        <translation>a drive was not ACTIVE during the check: nothing can move</translation>
    </message>
    <message>
        <source>all seven ACTIVE throughout</source>
        <translation>all seven ACTIVE throughout</translation>
    </message>
    <message>
        <source>the controller's messages did not carry the control mode</source>
        <translation>the controller's messages did not carry the control mode</translation>
    </message>
    <message>
        <source>suitable: the admittance commands joint positions, which position control follows stiffly (the thesis's set-up)</source>
        <translation>suitable: the admittance commands joint positions, which position control follows stiffly (the thesis's set-up)</translation>
    </message>
    <message>
        <source>suitable: joint positions through the robot's joint springs (also the mode a torque overlay needs); the springs add their compliance to the admittance's</source>
        <translation>suitable: joint positions through the robot's joint springs (also the mode a torque overlay needs); the springs add their compliance to the admittance's</translation>
    </message>
    <message>
        <source>not suitable: a Cartesian spring between the commanded joints and the robot changes the admittance's stiffness</source>
        <translation>not suitable: a Cartesian spring between the commanded joints and the robot changes the admittance's stiffness</translation>
    </message>
    <message>
        <source>no control mode: the application's motion sets none</source>
        <translation>no control mode: the application's motion sets none</translation>
    </message>
    <message>
        <source>smallest margin A%1 %2° (limits of %3)</source>
        <translation>smallest margin A%1 %2° (limits of %3)</translation>
    </message>
    <message>
        <source>A%1 is within the supervisor's %2° margin (or beyond its limit): the loop would stop at once</source>
        <translation>A%1 is within the supervisor's %2° margin (or beyond its limit): the loop would stop at once</translation>
    </message>
    <message>
        <source>A%1 is within %2° of its limit: little room for the cleaning's motion</source>
        <translation>A%1 is within %2° of its limit: little room for the cleaning's motion</translation>
    </message>
    <message>
        <source>every joint at least %1° inside its limits</source>
        <translation>every joint at least %1° inside its limits</translation>
    </message>
    <message>
        <source>mismatch %1 N at the flange (flange frame [%2, %3, %4] N; ≈ %5 kg): measured %6 N, tool file '%7' %8 N</source>
        <translation>mismatch %1 N at the flange (flange frame [%2, %3, %4] N; ≈ %5 kg): measured %6 N, tool file '%7' %8 N</translation>
    </message>
    <message>
        <source>τ_ext not reported</source>
        <translation>τ_ext not reported</translation>
    </message>
    <message>
        <source>the controller's messages did not carry the external torques</source>
        <translation>the controller's messages did not carry the external torques</translation>
    </message>
    <message>
        <source>not judged: the robot moved during the check</source>
        <translation>not judged: the robot moved during the check</translation>
    </message>
    <message>
        <source>above %1 N: the tool file does not describe what is mounted (the cleaning presses 10 N)</source>
        <translation>above %1 N: the tool file does not describe what is mounted (the cleaning presses 10 N)</translation>
    </message>
    <message>
        <source>within %1 N of the tool file's weight</source>
        <translation>within %1 N of the tool file's weight</translation>
    </message>
    <message>
        <source>ACTIVE</source>
        <translation>ACTIVE</translation>
    </message>
    <message>
        <source>released</source>
        <translation>released</translation>
    </message>
    <message>
        <source>smartPAD %1, external A %2, external B %3, partner %4</source>
        <translation>smartPAD %1, external A %2, external B %3, partner %4</translation>
    </message>
    <message>
        <source>the controller's FRI I/O did not carry the four EStop.* circuits</source>
        <translation>the controller's FRI I/O did not carry the four EStop.* circuits</translation>
    </message>
    <message>
        <source>an e-stop was active during the check:%1</source>
        <translation>an e-stop was active during the check:%1</translation>
    </message>
    <message>
        <source>all four circuits released throughout</source>
        <translation>all four circuits released throughout</translation>
    </message>
    <message>
        <source>%1 of %2 terminals set (%3); brush output %4</source>
        <translation>%1 of %2 terminals set (%3); brush output %4</translation>
    </message>
    <message>
        <source>none</source>
        <translation>none</translation>
    </message>
    <message>
        <source>ON</source>
        <translation>ON</translation>
    </message>
    <message>
        <source>off</source>
        <translation>off</translation>
    </message>
    <message>
        <source>the controller's FRI I/O did not carry IOBox.Terminals</source>
        <translation>the controller's FRI I/O did not carry IOBox.Terminals</translation>
    </message>
    <message>
        <source>in %1 states the terminals contradicted the e-stop circuits (%2)</source>
        <translation>in %1 states the terminals contradicted the e-stop circuits (%2)</translation>
    </message>
    <message>
        <source>the brush motor's output was on while nothing was commanded</source>
        <translation>the brush motor's output was on while nothing was commanded</translation>
    </message>
    <message>
        <source>the e-stop terminals agree with the circuits; the brush output is off</source>
        <translation>the e-stop terminals agree with the circuits; the brush output is off</translation>
    </message>
    <message>
        <source>no timestamps</source>
        <translation>no timestamps</translation>
    </message>
    <message>
        <source>the controller's messages carried no (or too few) timestamps</source>
        <translation>the controller's messages carried no (or too few) timestamps</translation>
    </message>
    <message>
        <source>spacing %1–%2 ms (p99 %3 ms) against %4 ms; from the cycles p99 %5 ms, max %6 ms; drift %7 ppm against this PC; offset %8 s</source>
        <translation>spacing %1–%2 ms (p99 %3 ms) against %4 ms; from the cycles p99 %5 ms, max %6 ms; drift %7 ppm against this PC; offset %8 s</translation>
    </message>
    <message>
        <source>%1; %2</source>
        <translation>%1; %2</translation>
    </message>
    <message>
        <source>%1 stamps stood or ran back</source>
        <translation>%1 stamps stood or ran back</translation>
    </message>
    <message>
        <source>p99 off the cycles above %1 % of the period</source>
        <translation>p99 off the cycles above %1 % of the period</translation>
    </message>
    <message>
        <source>worst off the cycles above %1 % of the period</source>
        <translation>worst off the cycles above %1 % of the period</translation>
    </message>
    <message>
        <source>drift beyond ±%1 ppm</source>
        <translation>drift beyond ±%1 ppm</translation>
    </message>
    <message>
        <source>irregular: %1. The loop's time runs on the controller's cycles (its sequence counter), not on these stamps, but records that use them will be irregular too</source>
        <translation>irregular: %1. The loop's time runs on the controller's cycles (its sequence counter), not on these stamps, but records that use them will be irregular too</translation>
    </message>
    <message>
        <source>regular: p99 within %1 % and worst within %2 % of the period, drift within ±%3 ppm</source>
        <translation>regular: p99 within %1 % and worst within %2 % of the period, drift within ±%3 ppm</translation>
    </message>
</context>
<context>
    <name>cleaning</name>
    <message>
        <source>%1%2</source>
        <translation>%1%2</translation>
    </message>
    <message>
        <source>%1: must be within %2–%3 %4</source>
        <translation>%1: must be within %2–%3 %4</translation>
    </message>
    <message>
        <source>force_limit_n: must be above force_n</source>
        <translation>force_limit_n: must be above force_n</translation>
    </message>
    <message>
        <source>normal_stiffness_n_per_m: force_n / normal_stiffness_n_per_m must reach 3 cm beyond the standoff</source>
        <translation>normal_stiffness_n_per_m: force_n / normal_stiffness_n_per_m must reach 3 cm beyond the standoff</translation>
    </message>
    <message>
        <source>heel back</source>
        <translation>heel back</translation>
    </message>
    <message>
        <source>side +y, behind</source>
        <translation>side +y, behind</translation>
    </message>
    <message>
        <source>side +y, in front</source>
        <translation>side +y, in front</translation>
    </message>
    <message>
        <source>top</source>
        <translation>top</translation>
    </message>
    <message>
        <source>toe front</source>
        <translation>toe front</translation>
    </message>
    <message>
        <source>side -y</source>
        <translation>side -y</translation>
    </message>
    <message>
        <source>cleaning settings: %1</source>
        <translation>cleaning settings: %1</translation>
    </message>
    <message>
        <source>the shoe has no surface with regions to plan on</source>
        <translation>the shoe has no surface with regions to plan on</translation>
    </message>
    <message>
        <source>the robot is not of the iiwa's structure: no analytic IK</source>
        <translation>the robot is not of the iiwa's structure: no analytic IK</translation>
    </message>
    <message>
        <source>the shoe has no upper above its sole</source>
        <translation>the shoe has no upper above its sole</translation>
    </message>
    <message>
        <source>across x=%1 mm</source>
        <translation>across x=%1 mm</translation>
    </message>
    <message>
        <source>toe front y=%1 mm</source>
        <translation>toe front y=%1 mm</translation>
    </message>
    <message>
        <source>heel back y=%1 mm</source>
        <translation>heel back y=%1 mm</translation>
    </message>
    <message>
        <source>no configuration reaches it</source>
        <translation>no configuration reaches it</translation>
    </message>
    <message>
        <source>a joint would come within %1° of its limit</source>
        <translation>a joint would come within %1° of its limit</translation>
    </message>
    <message>
        <source>the arm or the tool's body comes closer to the shoe than %1 mm</source>
        <translation>the arm or the tool's body comes closer to the shoe than %1 mm</translation>
    </message>
    <message>
        <source>the arm would change its configuration inside the stroke</source>
        <translation>the arm would change its configuration inside the stroke</translation>
    </message>
    <message>
        <source>touch '%1': the shoe has no surface there</source>
        <translation>touch '%1': the shoe has no surface there</translation>
    </message>
    <message>
        <source>touch '%1': %2</source>
        <translation>touch '%1': %2</translation>
    </message>
    <message>
        <source>stroke '%1': %2</source>
        <translation>stroke '%1': %2</translation>
    </message>
    <message>
        <source>%1, first half</source>
        <translation>%1, first half</translation>
    </message>
    <message>
        <source>%1, second half</source>
        <translation>%1, second half</translation>
    </message>
    <message>
        <source>no stroke reaches the shoe's upper</source>
        <translation>no stroke reaches the shoe's upper</translation>
    </message>
    <message>
        <source>'touch %1'</source>
        <translation>'touch %1'</translation>
    </message>
    <message>
        <source>stroke '%1'</source>
        <translation>stroke '%1'</translation>
    </message>
    <message>
        <source>%1: no clear way to it from the touch before</source>
        <translation>%1: no clear way to it from the touch before</translation>
    </message>
    <message>
        <source>%1: no clear way to it from the stroke before</source>
        <translation>%1: no clear way to it from the stroke before</translation>
    </message>
    <message>
        <source>%1: no clear way up from its start</source>
        <translation>%1: no clear way up from its start</translation>
    </message>
    <message>
        <source>%1: no clear way down to it from above</source>
        <translation>%1: no clear way down to it from above</translation>
    </message>
    <message>
        <source>the plan has no shoe to plan again</source>
        <translation>the plan has no shoe to plan again</translation>
    </message>
    <message>
        <source>the shoe has no surface to brush</source>
        <translation>the shoe has no surface to brush</translation>
    </message>
    <message>
        <source>the plan cannot be made: %1</source>
        <translation>the plan cannot be made: %1</translation>
    </message>
</context>
<context>
    <name>experiment</name>
    <message>
        <source>step_rad: %1 rad on A%2 is above v_max·T = %3 rad at a period of %4 ms (%5 rad/s)</source>
        <translation>step_rad: %1 rad on A%2 is above v_max·T = %3 rad at a period of %4 ms (%5 rad/s)</translation>
    </message>
</context>
<context>
    <name>ik</name>
    <message>
        <source>joint %1 outside its limits</source>
        <translation>joint %1 outside its limits</translation>
    </message>
    <message>
        <source>shoulder singularity (joints 1 and 3 aligned, or W on the base axis)</source>
        <translation>shoulder singularity (joints 1 and 3 aligned, or W on the base axis)</translation>
    </message>
    <message>
        <source>elbow singularity (arm stretched)</source>
        <translation>elbow singularity (arm stretched)</translation>
    </message>
    <message>
        <source>wrist singularity (joints 5 and 7 aligned)</source>
        <translation>wrist singularity (joints 5 and 7 aligned)</translation>
    </message>
    <message>
        <source>unreachable: the wrist point is out of the arm's reach</source>
        <translation>unreachable: the wrist point is out of the arm's reach</translation>
    </message>
    <message>
        <source>invalid pose: NaN/Inf, or the rotation is not orthonormal</source>
        <translation>invalid pose: NaN/Inf, or the rotation is not orthonormal</translation>
    </message>
    <message>
        <source>the robot description is not of the iiwa's structure</source>
        <translation>the robot description is not of the iiwa's structure</translation>
    </message>
    <message>
        <source>unknown</source>
        <translation>unknown</translation>
    </message>
</context>
<context>
    <name>line</name>
    <message>
        <source>the target pose is not finite</source>
        <translation>the target pose is not finite</translation>
    </message>
    <message>
        <source>the robot is not of the iiwa's structure: no analytic IK</source>
        <translation>the robot is not of the iiwa's structure: no analytic IK</translation>
    </message>
    <message>
        <source>the elbow angle is undefined at the start (arm stretched or wrist on the base axis)</source>
        <translation>the elbow angle is undefined at the start (arm stretched or wrist on the base axis)</translation>
    </message>
    <message>
        <source>the target elbow angle is not finite</source>
        <translation>the target elbow angle is not finite</translation>
    </message>
    <message>
        <source>the line leaves the reachable space at %1 % of its length: configuration changes</source>
        <translation>the line leaves the reachable space at %1 % of its length: configuration changes</translation>
    </message>
    <message>
        <source>the line leaves the reachable space at %1 % of its length: %2</source>
        <translation>the line leaves the reachable space at %1 % of its length: %2</translation>
    </message>
</context>
<context>
    <name>link</name>
    <message>
        <source>FRI: %1</source>
        <translation>FRI: %1</translation>
    </message>
    <message>
        <source>nothing arrived on port %1</source>
        <translation>nothing arrived on port %1</translation>
    </message>
    <message>
        <source>FRI: no monitoring message for %1 periods (link lost)</source>
        <translation>FRI: no monitoring message for %1 periods (link lost)</translation>
    </message>
    <message>
        <source>FRI: no monitoring message for %1 periods (link lost); since the last one: %2</source>
        <translation>FRI: no monitoring message for %1 periods (link lost); since the last one: %2</translation>
    </message>
    <message>
        <source>FRI: no monitoring message within %1 s</source>
        <translation>FRI: no monitoring message within %1 s</translation>
    </message>
    <message>
        <source>FRI: no monitoring message within %1 s: %2</source>
        <translation>FRI: no monitoring message within %1 s: %2</translation>
    </message>
    <message>
        <source>FRI: receive failed</source>
        <translation>FRI: receive failed</translation>
    </message>
    <message>
        <source>FRI: the controller ended the session (IDLE)</source>
        <translation>FRI: the controller ended the session (IDLE)</translation>
    </message>
    <message>
        <source>FRI: link stopped</source>
        <translation>FRI: link stopped</translation>
    </message>
    <message>
        <source>the robot's FRI period is %1 ms, the loop's %2 ms</source>
        <translation>the robot's FRI period is %1 ms, the loop's %2 ms</translation>
    </message>
    <message>
        <source>the robot's FRI period is %1 ms, at which the controller settings are not valid: %2</source>
        <translation>the robot's FRI period is %1 ms, at which the controller settings are not valid: %2</translation>
    </message>
    <message>
        <source>socket: %1</source>
        <translation>socket: %1</translation>
    </message>
    <message>
        <source>cannot bind %1: %2</source>
        <translation>cannot bind %1: %2</translation>
    </message>
    <message>
        <source>expected auto, 1.14, 1.15, 1.16 or 2.7, got '%1'</source>
        <translation>expected auto, 1.14, 1.15, 1.16 or 2.7, got '%1'</translation>
    </message>
    <message>
        <source>1 datagram from %1</source>
        <translation>1 datagram from %1</translation>
    </message>
    <message>
        <source>%1 datagrams from %2</source>
        <translation>%1 datagrams from %2</translation>
    </message>
    <message>
        <source>%1 (and other ports)</source>
        <translation>%1 (and other ports)</translation>
    </message>
    <message>
        <source>FRI 1.15 or 2.7</source>
        <translation>FRI 1.15 or 2.7</translation>
    </message>
    <message>
        <source>none an %1 monitoring message</source>
        <translation>none an %1 monitoring message</translation>
    </message>
    <message>
        <source>%1 not an %2 monitoring message</source>
        <translation>%1 not an %2 monitoring message</translation>
    </message>
    <message>
        <source>all decodable as both 1.15 and 2.7 (none taken)</source>
        <translation>all decodable as both 1.15 and 2.7 (none taken)</translation>
    </message>
    <message>
        <source>%1 decodable as both 1.15 and 2.7 (not taken)</source>
        <translation>%1 decodable as both 1.15 and 2.7 (not taken)</translation>
    </message>
    <message>
        <source>all without connectionInfo</source>
        <translation>all without connectionInfo</translation>
    </message>
    <message>
        <source>%1 without connectionInfo</source>
        <translation>%1 without connectionInfo</translation>
    </message>
    <message>
        <source>all IDLE (the controller's FRI session has not started)</source>
        <translation>all IDLE (the controller's FRI session has not started)</translation>
    </message>
    <message>
        <source>%1 IDLE before a session</source>
        <translation>%1 IDLE before a session</translation>
    </message>
    <message>
        <source>they look like FRI 2.7 (length + CRC-32 framing)</source>
        <translation>they look like FRI 2.7 (length + CRC-32 framing)</translation>
    </message>
    <message>
        <source>%1 of them look like FRI 2.7 (length + CRC-32 framing)</source>
        <translation>%1 of them look like FRI 2.7 (length + CRC-32 framing)</translation>
    </message>
    <message>
        <source>they decode as FRI 1.15 (bare protobuf, no framing)</source>
        <translation>they decode as FRI 1.15 (bare protobuf, no framing)</translation>
    </message>
    <message>
        <source>%1 of them decode as FRI 1.15 (bare protobuf, no framing)</source>
        <translation>%1 of them decode as FRI 1.15 (bare protobuf, no framing)</translation>
    </message>
    <message>
        <source>%1: try --fri %2 or --fri auto</source>
        <translation>%1: try --fri %2 or --fri auto</translation>
    </message>
    <message>
        <source>%1 refused: not the session's controller %2</source>
        <translation>%1 refused: not the session's controller %2</translation>
    </message>
    <message>
        <source>%1 refused: not the controller %2</source>
        <translation>%1 refused: not the controller %2</translation>
    </message>
    <message>
        <source>expected HOST[:PORT] with a port in 1–65535, got '%1'</source>
        <translation>expected HOST[:PORT] with a port in 1–65535, got '%1'</translation>
    </message>
    <message>
        <source>expected HOST[:PORT], got '%1'</source>
        <translation>expected HOST[:PORT], got '%1'</translation>
    </message>
    <message>
        <source>cannot resolve host '%1' to an IPv4 address</source>
        <translation>cannot resolve host '%1' to an IPv4 address</translation>
    </message>
</context>
<context>
    <name>list</name>
    <message>
        <source>%1 (%2)</source>
        <translation>%1 (%2)</translation>
    </message>
    <message>
        <source>%1, %2</source>
        <translation>%1, %2</translation>
    </message>
    <message>
        <source>%1; %2</source>
        <translation>%1; %2</translation>
    </message>
</context>
<context>
    <name>loop</name>
    <message>
        <source>step: A%1 is not a number</source>
        <translation>step: A%1 is not a number</translation>
    </message>
    <message>
        <source>step: A%1 beyond its joint limit</source>
        <translation>step: A%1 beyond its joint limit</translation>
    </message>
    <message>
        <source>step: A%1 would travel %2 rad in one cycle, above v_max·T = %3 rad (%4 rad/s × %5 s)</source>
        <translation>step: A%1 would travel %2 rad in one cycle, above v_max·T = %3 rad (%4 rad/s × %5 s)</translation>
    </message>
    <message>
        <source>stopped: acknowledge first</source>
        <translation>stopped: acknowledge first</translation>
    </message>
    <message>
        <source>path: A%1 starts away from the present reference: move to its start first</source>
        <translation>path: A%1 starts away from the present reference: move to its start first</translation>
    </message>
</context>
<context>
    <name>main</name>
    <message>
        <source>Capek Console cannot start</source>
        <translation>Capek Console cannot start</translation>
    </message>
    <message>
        <source>The start options are listed by capek-console --help.</source>
        <translation>The start options are listed by capek-console --help.</translation>
    </message>
    <message>
        <source>expected a number in [%1, %2], got '%3'</source>
        <translation>expected a number in [%1, %2], got '%3'</translation>
    </message>
    <message>
        <source>unexpected argument (see --help)</source>
        <translation>unexpected argument (see --help)</translation>
    </message>
    <message>
        <source>embedded simulated cell</source>
        <translation>embedded simulated cell</translation>
    </message>
    <message>
        <source>only with --robot</source>
        <translation>only with --robot</translation>
    </message>
    <message>
        <source>expected HOST[:PORT] with a port in 1…65535, got '%1'</source>
        <translation>expected HOST[:PORT] with a port in 1…65535, got '%1'</translation>
    </message>
    <message>
        <source>robot %1 over FRI %2</source>
        <translation>robot %1 over FRI %2</translation>
    </message>
    <message>
        <source>robot %1 over FRI</source>
        <translation>robot %1 over FRI</translation>
    </message>
    <message>
        <source>expected en or cs, got '%1'</source>
        <translation>expected en or cs, got '%1'</translation>
    </message>
    <message>
        <source>expected one of %1, got '%2'</source>
        <translation>expected one of %1, got '%2'</translation>
    </message>
</context>
<context>
    <name>recorder</name>
    <message>
        <source>no output stream</source>
        <translation>no output stream</translation>
    </message>
    <message>
        <source>cannot create</source>
        <translation>cannot create</translation>
    </message>
    <message>
        <source>write after close</source>
        <translation>write after close</translation>
    </message>
    <message>
        <source>write failed</source>
        <translation>write failed</translation>
    </message>
    <message>
        <source>flush failed</source>
        <translation>flush failed</translation>
    </message>
    <message>
        <source>close failed</source>
        <translation>close failed</translation>
    </message>
    <message>
        <source>%1: %2</source>
        <translation>%1: %2</translation>
    </message>
    <message>
        <source>%1 '%2'</source>
        <translation>%1 '%2'</translation>
    </message>
    <message>
        <source>%1 '%2': %3</source>
        <translation>%1 '%2': %3</translation>
    </message>
    <message>
        <source>already recording to '%1'</source>
        <translation>already recording to '%1'</translation>
    </message>
    <message>
        <source>cannot create directory '%1': %2</source>
        <translation>cannot create directory '%1': %2</translation>
    </message>
    <message>
        <source>cannot create '%1': %2</source>
        <translation>cannot create '%1': %2</translation>
    </message>
    <message>
        <source>cannot start the recorder thread: %1</source>
        <translation>cannot start the recorder thread: %1</translation>
    </message>
    <message>
        <source>cannot write '%1': %2</source>
        <translation>cannot write '%1': %2</translation>
    </message>
    <message>
        <source>cannot sync '%1': %2</source>
        <translation>cannot sync '%1': %2</translation>
    </message>
    <message>
        <source>cannot close '%1': %2</source>
        <translation>cannot close '%1': %2</translation>
    </message>
</context>
<context>
    <name>settings</name>
    <message>
        <source>must lie in [%1, %2], got %3</source>
        <translation>must lie in [%1, %2], got %3</translation>
    </message>
    <message>
        <source>expected thesis or robust, got '%1'</source>
        <translation>expected thesis or robust, got '%1'</translation>
    </message>
    <message>
        <source>%1: %2</source>
        <translation>%1: %2</translation>
    </message>
</context>
<context>
    <name>shoe</name>
    <message>
        <source>%1%2</source>
        <translation>%1%2</translation>
    </message>
    <message>
        <source>the shoe found %1, %2, %3 mm and %4° from where expected (fit %5 mm RMS)</source>
        <translation>the shoe found %1, %2, %3 mm and %4° from where expected (fit %5 mm RMS)</translation>
    </message>
    <message>
        <source>%1, where it cannot be brushed: %2</source>
        <translation>%1, where it cannot be brushed: %2</translation>
    </message>
    <message>
        <source>its strokes differ from the plan's</source>
        <translation>its strokes differ from the plan's</translation>
    </message>
    <message>
        <source>only %1 touches found the shoe (4 are needed)</source>
        <translation>only %1 touches found the shoe (4 are needed)</translation>
    </message>
    <message>
        <source>touch %1 is %2 mm from the shoe's surface as fitted (more than %3 mm): the shoe is not the one described, or something else was touched</source>
        <translation>touch %1 is %2 mm from the shoe's surface as fitted (more than %3 mm): the shoe is not the one described, or something else was touched</translation>
    </message>
    <message>
        <source>must not be empty</source>
        <translation>must not be empty</translation>
    </message>
    <message>
        <source>has both primitives and mesh: give one of them</source>
        <translation>has both primitives and mesh: give one of them</translation>
    </message>
    <message>
        <source>needs primitives (boxes and ellipsoids) or a mesh (a scan's file)</source>
        <translation>needs primitives (boxes and ellipsoids) or a mesh (a scan's file)</translation>
    </message>
    <message>
        <source>the shoe must stand within the arm's reach (|xy| ≤ 0.85 m, 0 ≤ z ≤ 1.2 m)</source>
        <translation>the shoe must stand within the arm's reach (|xy| ≤ 0.85 m, 0 ≤ z ≤ 1.2 m)</translation>
    </message>
    <message>
        <source>must be letters, digits, _ or - (the cell's geom is shoe_&lt;name&gt;), got '%1'</source>
        <translation>must be letters, digits, _ or - (the cell's geom is shoe_&lt;name&gt;), got '%1'</translation>
    </message>
    <message>
        <source>expected box or ellipsoid, got '%1'</source>
        <translation>expected box or ellipsoid, got '%1'</translation>
    </message>
    <message>
        <source>must be positive, got %1</source>
        <translation>must be positive, got %1</translation>
    </message>
    <message>
        <source>must be at most %1 m (metres, not millimetres), got %2</source>
        <translation>must be at most %1 m (metres, not millimetres), got %2</translation>
    </message>
    <message>
        <source>must lie within %1 m of the shoe's origin (metres, not millimetres)</source>
        <translation>must lie within %1 m of the shoe's origin (metres, not millimetres)</translation>
    </message>
    <message>
        <source>unknown region '%1' (expected sole, toe, vamp, quarters or heel)</source>
        <translation>unknown region '%1' (expected sole, toe, vamp, quarters or heel)</translation>
    </message>
    <message>
        <source>expected a list of at least one primitive</source>
        <translation>expected a list of at least one primitive</translation>
    </message>
    <message>
        <source>duplicate primitive name '%1' (also %2)</source>
        <translation>duplicate primitive name '%1' (also %2)</translation>
    </message>
    <message>
        <source>leave nothing but the sole to brush: no visible primitive outside the sole region</source>
        <translation>leave nothing but the sole to brush: no visible primitive outside the sole region</translation>
    </message>
</context>
<context>
    <name>tool</name>
    <message>
        <source>must lie within %1 m of the flange (metres, not millimetres)</source>
        <translation>must lie within %1 m of the flange (metres, not millimetres)</translation>
    </message>
    <message>
        <source>must not be empty</source>
        <translation>must not be empty</translation>
    </message>
    <message>
        <source>must be positive, got %1</source>
        <translation>must be positive, got %1</translation>
    </message>
    <message>
        <source>must be within ±360°</source>
        <translation>must be within ±360°</translation>
    </message>
    <message>
        <source>must be positive and at most 0.5 m, got %1</source>
        <translation>must be positive and at most 0.5 m, got %1</translation>
    </message>
    <message>
        <source>expected a list of parts (empty for no tool)</source>
        <translation>expected a list of parts (empty for no tool)</translation>
    </message>
    <message>
        <source>at most %1 parts, got %2</source>
        <translation>at most %1 parts, got %2</translation>
    </message>
    <message>
        <source>duplicate part name '%1' (also %2)</source>
        <translation>duplicate part name '%1' (also %2)</translation>
    </message>
    <message>
        <source>total mass %1 kg exceeds the iiwa 7's payload of %2 kg</source>
        <translation>total mass %1 kg exceeds the iiwa 7's payload of %2 kg</translation>
    </message>
</context>
<context>
    <name>yaml</name>
    <message>
        <source>cannot open the file</source>
        <translation>cannot open the file</translation>
    </message>
    <message>
        <source>must be %1 (signals in order)</source>
        <translation>must be %1 (signals in order)</translation>
    </message>
    <message>
        <source>unknown role '%1' (none, estop_external_a, estop_external_b, estop_partner, brush_output)</source>
        <translation>unknown role '%1' (none, estop_external_a, estop_external_b, estop_partner, brush_output)</translation>
    </message>
    <message>
        <source>expected true or false</source>
        <translation>expected true or false</translation>
    </message>
    <message>
        <source>expected a map of named poses</source>
        <translation>expected a map of named poses</translation>
    </message>
    <message>
        <source>must be greater than position_min_deg</source>
        <translation>must be greater than position_min_deg</translation>
    </message>
    <message>
        <source>must lie within ±360°</source>
        <translation>must lie within ±360°</translation>
    </message>
    <message>
        <source>must be positive</source>
        <translation>must be positive</translation>
    </message>
    <message>
        <source>not a physical inertia (must be positive definite, principal moments obeying the triangle inequality)</source>
        <translation>not a physical inertia (must be positive definite, principal moments obeying the triangle inequality)</translation>
    </message>
    <message>
        <source>YAML syntax error: %1</source>
        <translation>YAML syntax error: %1</translation>
    </message>
    <message>
        <source>expected a map of keys</source>
        <translation>expected a map of keys</translation>
    </message>
    <message>
        <source>unknown key (expected one of: %1)</source>
        <translation>unknown key (expected one of: %1)</translation>
    </message>
    <message>
        <source>missing required key</source>
        <translation>missing required key</translation>
    </message>
    <message>
        <source>expected a list</source>
        <translation>expected a list</translation>
    </message>
    <message>
        <source>expected exactly %1 entries, got %2</source>
        <translation>expected exactly %1 entries, got %2</translation>
    </message>
    <message>
        <source>expected a number</source>
        <translation>expected a number</translation>
    </message>
    <message>
        <source>expected a number, got '%1'</source>
        <translation>expected a number, got '%1'</translation>
    </message>
    <message>
        <source>must be a finite number, got '%1'</source>
        <translation>must be a finite number, got '%1'</translation>
    </message>
    <message>
        <source>expected a string</source>
        <translation>expected a string</translation>
    </message>
</context>
</TS>