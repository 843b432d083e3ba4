<?xml version='1.0' encoding='utf-8'?>
<TS version="2.1" language="en_US">
<context>
    <name>Replay</name>
    <message>
        <location filename="../widgets/replay_data.cpp" line="36" />
        <source>%1: no samples.csv in this folder</source>
        <translation>%1: no samples.csv in this folder</translation>
    </message>
    <message>
        <location filename="../widgets/replay_data.cpp" line="37" />
        <source>%1: no samples.csv, and %2 other CSV files: open one of them</source>
        <translation>%1: no samples.csv, and %2 other CSV files: open one of them</translation>
    </message>
    <message>
        <location filename="../widgets/replay_data.cpp" line="47" />
        <source>%1: no such file or folder</source>
        <translation>%1: no such file or folder</translation>
    </message>
    <message>
        <location filename="../widgets/replay_data.cpp" line="71" />
        <source>no meta.json beside the CSV: settings, tool and fault codes unknown</source>
        <translation>no meta.json beside the CSV: settings, tool and fault codes unknown</translation>
    </message>
</context>
<context>
    <name>ReplayInfo</name>
    <message>
        <location filename="../widgets/replay_info.cpp" line="32" />
        <source>File</source>
        <translation>File</translation>
    </message>
    <message>
        <location filename="../widgets/replay_info.cpp" line="33" />
        <source>CSV</source>
        <translation>CSV</translation>
    </message>
    <message>
        <location filename="../widgets/replay_info.cpp" line="34" />
        <source>Rows</source>
        <translation>Rows</translation>
    </message>
    <message>
        <location filename="../widgets/replay_info.cpp" line="35" />
        <source>Time</source>
        <translation>Time</translation>
    </message>
    <message>
        <location filename="../widgets/replay_info.cpp" line="35" />
        <source>%1 s to %2 s</source>
        <translation>%1 s to %2 s</translation>
    </message>
    <message>
        <location filename="../widgets/replay_info.cpp" line="36" />
        <source>Columns</source>
        <translation>Columns</translation>
    </message>
    <message>
        <location filename="../widgets/replay_info.cpp" line="38" />
        <source>meta.json</source>
        <translation>meta.json</translation>
    </message>
    <message>
        <location filename="../widgets/replay_info.cpp" line="46" />
        <source>Program</source>
        <translation>Program</translation>
    </message>
    <message>
        <location filename="../widgets/replay_info.cpp" line="47" />
        <source>Started (UTC)</source>
        <translation>Started (UTC)</translation>
    </message>
    <message>
        <location filename="../widgets/replay_info.cpp" line="50" />
        <source>Command line</source>
        <translation>Command line</translation>
    </message>
    <message>
        <location filename="../widgets/replay_info.cpp" line="51" />
        <source>Period</source>
        <translation>Period</translation>
    </message>
    <message>
        <location filename="../widgets/replay_info.cpp" line="51" />
        <source>%1 ms</source>
        <translation>%1 ms</translation>
    </message>
    <message>
        <location filename="../widgets/replay_info.cpp" line="52" />
        <source>Robot</source>
        <translation>Robot</translation>
    </message>
    <message>
        <location filename="../widgets/replay_info.cpp" line="53" />
        <source>Tool</source>
        <translation>Tool</translation>
    </message>
    <message>
        <location filename="../widgets/replay_info.cpp" line="54" />
        <source>Controller mode</source>
        <translation>Controller mode</translation>
    </message>
    <message>
        <location filename="../widgets/replay_info.cpp" line="54" />
        <source>none</source>
        <translation>none</translation>
    </message>
    <message>
        <location filename="../widgets/replay_info.cpp" line="55" />
        <source>Random seed</source>
        <translation>Random seed</translation>
    </message>
    <message>
        <location filename="../widgets/replay_info.cpp" line="58" />
        <source>Parameters</source>
        <translation>Parameters</translation>
    </message>
    <message>
        <location filename="../widgets/replay_info.cpp" line="67" />
        <source>Fault codes</source>
        <translation>Fault codes</translation>
    </message>
    <message>
        <location filename="../widgets/replay_info.cpp" line="73" />
        <source>Settings</source>
        <translation>Settings</translation>
    </message>
</context>
<context>
    <name>TargetText</name>
    <message>
        <location filename="../widgets/target_text.cpp" line="26" />
        <source>Target: %1</source>
        <translation>Target: %1</translation>
    </message>
    <message>
        <location filename="../widgets/target_text.cpp" line="27" />
        <source>Target: %1 — %2</source>
        <translation>Target: %1 — %2</translation>
    </message>
    <message>
        <location filename="../widgets/target_text.cpp" line="29" />
        <source>Duration: %1</source>
        <translation>Duration: %1</translation>
    </message>
    <message>
        <location filename="../widgets/target_text.cpp" line="30" />
        <source>The target is shown in blue in the 3D view.</source>
        <translation>The target is shown in blue in the 3D view.</translation>
    </message>
</context>
<context>
    <name>Texts</name>
    <message>
        <location filename="../widgets/cause_texts.cpp" line="39" />
        <location filename="../widgets/texts.cpp" line="10" />
        <source>no stop</source>
        <translation>no stop</translation>
    </message>
    <message>
        <location filename="../widgets/cause_texts.cpp" line="40" />
        <source>software stop pressed on the console</source>
        <translation>software stop pressed on the console</translation>
    </message>
    <message>
        <location filename="../widgets/cause_texts.cpp" line="41" />
        <source>smartPAD e-stop pressed</source>
        <translation>smartPAD e-stop pressed</translation>
    </message>
    <message>
        <location filename="../widgets/cause_texts.cpp" line="43" />
        <source>external e-stop channels A and B open</source>
        <translation>external e-stop channels A and B open</translation>
    </message>
    <message>
        <location filename="../widgets/cause_texts.cpp" line="44" />
        <source>external channel A open</source>
        <translation>external channel A open</translation>
    </message>
    <message>
        <location filename="../widgets/cause_texts.cpp" line="44" />
        <source>external channel B open</source>
        <translation>external channel B open</translation>
    </message>
    <message>
        <location filename="../widgets/cause_texts.cpp" line="45" />
        <source>partner robot's e-stop pressed, or the jumper plug removed</source>
        <translation>partner robot's e-stop pressed, or the jumper plug removed</translation>
    </message>
    <message>
        <location filename="../widgets/cause_texts.cpp" line="46" />
        <source>robot controller in %1</source>
        <translation>robot controller in %1</translation>
    </message>
    <message>
        <location filename="../widgets/cause_texts.cpp" line="48" />
        <source>drives not all on (%1 %2)</source>
        <translation>drives not all on (%1 %2)</translation>
    </message>
    <message>
        <location filename="../widgets/cause_texts.cpp" line="50" />
        <source>link to the robot lost: no state since the session ended</source>
        <translation>link to the robot lost: no state since the session ended</translation>
    </message>
    <message>
        <location filename="../widgets/cause_texts.cpp" line="51" />
        <source>invalid measurement %1</source>
        <translation>invalid measurement %1</translation>
    </message>
    <message>
        <location filename="../widgets/cause_texts.cpp" line="52" />
        <source>the controller computed an invalid command %1</source>
        <translation>the controller computed an invalid command %1</translation>
    </message>
    <message>
        <location filename="../widgets/cause_texts.cpp" line="54" />
        <source>control period %1 s is not valid</source>
        <translation>control period %1 s is not valid</translation>
    </message>
    <message>
        <location filename="../widgets/cause_texts.cpp" line="55" />
        <source>command step of %1 is %2, more than its velocity limit allows (%3)</source>
        <translation>command step of %1 is %2, more than its velocity limit allows (%3)</translation>
    </message>
    <message>
        <location filename="../widgets/cause_texts.cpp" line="59" />
        <source>%1 commanded to %2, outside its range %3 to %4</source>
        <translation>%1 commanded to %2, outside its range %3 to %4</translation>
    </message>
    <message>
        <location filename="../widgets/cause_texts.cpp" line="61" />
        <source>%1 at %2, within %3 of its limit %4</source>
        <translation>%1 at %2, within %3 of its limit %4</translation>
    </message>
    <message>
        <location filename="../widgets/cause_texts.cpp" line="64" />
        <source>torque %1 N m over the limit %2 N m</source>
        <translation>torque %1 N m over the limit %2 N m</translation>
    </message>
    <message>
        <location filename="../widgets/cause_texts.cpp" line="65" />
        <source>force %1 N over the limit %2 N</source>
        <translation>force %1 N over the limit %2 N</translation>
    </message>
    <message>
        <location filename="../widgets/cause_texts.cpp" line="67" />
        <source>FRI link quality %1 while %2; good or better is needed</source>
        <translation>FRI link quality %1 while %2; good or better is needed</translation>
    </message>
    <message>
        <location filename="../widgets/texts.cpp" line="11" />
        <source>software stop (console)</source>
        <translation>software stop (console)</translation>
    </message>
    <message>
        <location filename="../widgets/texts.cpp" line="12" />
        <source>smartPAD emergency stop</source>
        <translation>smartPAD emergency stop</translation>
    </message>
    <message>
        <location filename="../widgets/texts.cpp" line="13" />
        <source>external emergency stop</source>
        <translation>external emergency stop</translation>
    </message>
    <message>
        <location filename="../widgets/texts.cpp" line="14" />
        <source>partner robot's emergency stop</source>
        <translation>partner robot's emergency stop</translation>
    </message>
    <message>
        <location filename="../widgets/texts.cpp" line="15" />
        <source>robot safety stop</source>
        <translation>robot safety stop</translation>
    </message>
    <message>
        <location filename="../widgets/texts.cpp" line="16" />
        <source>drives off</source>
        <translation>drives off</translation>
    </message>
    <message>
        <location filename="../widgets/cause_texts.cpp" line="49" />
        <location filename="../widgets/texts.cpp" line="17" />
        <source>link silent</source>
        <translation>link silent</translation>
    </message>
    <message>
        <location filename="../widgets/texts.cpp" line="18" />
        <source>non-finite measurement</source>
        <translation>non-finite measurement</translation>
    </message>
    <message>
        <location filename="../widgets/texts.cpp" line="19" />
        <source>non-finite command</source>
        <translation>non-finite command</translation>
    </message>
    <message>
        <location filename="../widgets/texts.cpp" line="20" />
        <source>command step too large</source>
        <translation>command step too large</translation>
    </message>
    <message>
        <location filename="../widgets/texts.cpp" line="21" />
        <source>joint limit margin</source>
        <translation>joint limit margin</translation>
    </message>
    <message>
        <location filename="../widgets/texts.cpp" line="22" />
        <source>force/torque limit</source>
        <translation>force/torque limit</translation>
    </message>
    <message>
        <location filename="../widgets/texts.cpp" line="23" />
        <source>connection quality too low</source>
        <translation>connection quality too low</translation>
    </message>
    <message>
        <location filename="../widgets/texts.cpp" line="24" />
        <source>link lost</source>
        <translation>link lost</translation>
    </message>
    <message>
        <location filename="../widgets/texts.cpp" line="26" />
        <source>unknown (%1)</source>
        <translation>unknown (%1)</translation>
    </message>
    <message>
        <location filename="../widgets/texts.cpp" line="31" />
        <source>normal</source>
        <translation>normal</translation>
    </message>
    <message>
        <location filename="../widgets/texts.cpp" line="32" />
        <source>safety stop 0</source>
        <translation>safety stop 0</translation>
    </message>
    <message>
        <location filename="../widgets/texts.cpp" line="33" />
        <source>safety stop 1</source>
        <translation>safety stop 1</translation>
    </message>
    <message>
        <location filename="../widgets/texts.cpp" line="34" />
        <source>safety stop 2</source>
        <translation>safety stop 2</translation>
    </message>
    <message>
        <location filename="../widgets/texts.cpp" line="41" />
        <source>T1 (reduced speed)</source>
        <translation>T1 (reduced speed)</translation>
    </message>
    <message>
        <location filename="../widgets/texts.cpp" line="42" />
        <source>T2</source>
        <translation>T2</translation>
    </message>
    <message>
        <location filename="../widgets/texts.cpp" line="43" />
        <source>automatic</source>
        <translation>automatic</translation>
    </message>
    <message>
        <location filename="../widgets/texts.cpp" line="50" />
        <source>off</source>
        <translation>off</translation>
    </message>
    <message>
        <location filename="../widgets/texts.cpp" line="51" />
        <source>switching</source>
        <translation>switching</translation>
    </message>
    <message>
        <location filename="../widgets/texts.cpp" line="52" />
        <source>on</source>
        <translation>on</translation>
    </message>
    <message>
        <location filename="../widgets/texts.cpp" line="59" />
        <source>idle</source>
        <translation>idle</translation>
    </message>
    <message>
        <location filename="../widgets/texts.cpp" line="60" />
        <source>monitoring (wait)</source>
        <translation>monitoring (wait)</translation>
    </message>
    <message>
        <location filename="../widgets/texts.cpp" line="61" />
        <source>monitoring (ready)</source>
        <translation>monitoring (ready)</translation>
    </message>
    <message>
        <location filename="../widgets/texts.cpp" line="62" />
        <source>commanding (wait)</source>
        <translation>commanding (wait)</translation>
    </message>
    <message>
        <location filename="../widgets/texts.cpp" line="63" />
        <source>commanding (active)</source>
        <translation>commanding (active)</translation>
    </message>
    <message>
        <location filename="../widgets/texts.cpp" line="70" />
        <source>poor</source>
        <translation>poor</translation>
    </message>
    <message>
        <location filename="../widgets/texts.cpp" line="71" />
        <source>fair</source>
        <translation>fair</translation>
    </message>
    <message>
        <location filename="../widgets/texts.cpp" line="72" />
        <source>good</source>
        <translation>good</translation>
    </message>
    <message>
        <location filename="../widgets/texts.cpp" line="73" />
        <source>excellent</source>
        <translation>excellent</translation>
    </message>
    <message>
        <location filename="../widgets/texts.cpp" line="84" />
        <source>sole</source>
        <translation>sole</translation>
    </message>
    <message>
        <location filename="../widgets/texts.cpp" line="85" />
        <source>toe</source>
        <translation>toe</translation>
    </message>
    <message>
        <location filename="../widgets/texts.cpp" line="86" />
        <source>vamp</source>
        <translation>vamp</translation>
    </message>
    <message>
        <location filename="../widgets/texts.cpp" line="87" />
        <source>quarters</source>
        <translation>quarters</translation>
    </message>
    <message>
        <location filename="../widgets/texts.cpp" line="88" />
        <source>heel</source>
        <translation>heel</translation>
    </message>
    <message>
        <location filename="../widgets/texts.cpp" line="100" />
        <source>about %1 s</source>
        <translation>about %1 s</translation>
    </message>
    <message>
        <location filename="../widgets/texts.cpp" line="101" />
        <source>about %1 min</source>
        <translation>about %1 min</translation>
    </message>
    <message>
        <location filename="../widgets/texts.cpp" line="102" />
        <source>about %1 min %2 s</source>
        <translation>about %1 min %2 s</translation>
    </message>
    <message>
        <location filename="../widgets/texts.cpp" line="106" />
        <source>The arm's first target is shown in blue in the 3D view. Keep clear of the arm.</source>
        <translation>The arm's first target is shown in blue in the 3D view. Keep clear of the arm.</translation>
    </message>
    <message>
        <location filename="../widgets/texts.cpp" line="108" />
        <source>Resume finding the shoe from touch %1 of %2? The brush stays still until the strokes.</source>
        <translation>Resume finding the shoe from touch %1 of %2? The brush stays still until the strokes.</translation>
    </message>
    <message>
        <location filename="../widgets/texts.cpp" line="113" />
        <source>Resume from stroke %1 of %2 (%3)? The brush runs again, pressing %4 N.</source>
        <translation>Resume from stroke %1 of %2 (%3)? The brush runs again, pressing %4 N.</translation>
    </message>
    <message>
        <location filename="../widgets/texts.cpp" line="120" />
        <source>Find the shoe by touching it at %1 points, then brush it where it is: %2 strokes, %3, pressing %4 N, the brush running.</source>
        <translation>Find the shoe by touching it at %1 points, then brush it where it is: %2 strokes, %3, pressing %4 N, the brush running.</translation>
    </message>
    <message>
        <location filename="../widgets/texts.cpp" line="127" />
        <source>Brush the shoe: %1 strokes, %2, pressing %3 N, the brush running.</source>
        <translation>Brush the shoe: %1 strokes, %2, pressing %3 N, the brush running.</translation>
    </message>
    <message>
        <location filename="../widgets/texts.cpp" line="145" />
        <source>across x = %1 mm</source>
        <translation>across x = %1 mm</translation>
    </message>
    <message>
        <location filename="../widgets/texts.cpp" line="146" />
        <source>toe front y = %1 mm</source>
        <translation>toe front y = %1 mm</translation>
    </message>
    <message>
        <location filename="../widgets/texts.cpp" line="147" />
        <source>heel back y = %1 mm</source>
        <translation>heel back y = %1 mm</translation>
    </message>
    <message>
        <location filename="../widgets/texts.cpp" line="148" />
        <source>%1, first half</source>
        <translation>%1, first half</translation>
    </message>
    <message>
        <location filename="../widgets/texts.cpp" line="149" />
        <source>%1, second half</source>
        <translation>%1, second half</translation>
    </message>
    <message>
        <location filename="../widgets/texts.cpp" line="152" />
        <source>touch: heel back</source>
        <translation>touch: heel back</translation>
    </message>
    <message>
        <location filename="../widgets/texts.cpp" line="153" />
        <source>touch: side +y, behind</source>
        <translation>touch: side +y, behind</translation>
    </message>
    <message>
        <location filename="../widgets/texts.cpp" line="154" />
        <source>touch: side +y, in front</source>
        <translation>touch: side +y, in front</translation>
    </message>
    <message>
        <location filename="../widgets/texts.cpp" line="155" />
        <source>touch: top</source>
        <translation>touch: top</translation>
    </message>
    <message>
        <location filename="../widgets/texts.cpp" line="156" />
        <source>touch: toe front</source>
        <translation>touch: toe front</translation>
    </message>
    <message>
        <location filename="../widgets/texts.cpp" line="157" />
        <source>touch: side -y</source>
        <translation>touch: side -y</translation>
    </message>
    <message>
        <location filename="../widgets/experiment_texts.cpp" line="9" />
        <source>Jacobian check</source>
        <translation>Jacobian check</translation>
    </message>
    <message>
        <location filename="../widgets/experiment_texts.cpp" line="10" />
        <source>Torque model error</source>
        <translation>Torque model error</translation>
    </message>
    <message>
        <location filename="../widgets/experiment_texts.cpp" line="11" />
        <source>Joint step response</source>
        <translation>Joint step response</translation>
    </message>
    <message>
        <location filename="../widgets/experiment_texts.cpp" line="12" />
        <source>Simulated force</source>
        <translation>Simulated force</translation>
    </message>
    <message>
        <location filename="../widgets/experiment_texts.cpp" line="13" />
        <source>Real force</source>
        <translation>Real force</translation>
    </message>
    <message>
        <location filename="../widgets/experiment_texts.cpp" line="14" />
        <source>Brush noise</source>
        <translation>Brush noise</translation>
    </message>
    <message>
        <location filename="../widgets/experiment_texts.cpp" line="20" />
        <source>Thesis 9.1: deflections x_d in steps along each axis through J⁺; the error of the measured deflection against |x_d|.</source>
        <translation>Thesis 9.1: deflections x_d in steps along each axis through J⁺; the error of the measured deflection against |x_d|.</translation>
    </message>
    <message>
        <location filename="../widgets/experiment_texts.cpp" line="23" />
        <source>Thesis 9.2: trajectory T1 without a tool; τ_ext of each joint at rest and in motion, and its spectral peaks.</source>
        <translation>Thesis 9.2: trajectory T1 without a tool; τ_ext of each joint at rest and in motion, and its spectral peaks.</translation>
    </message>
    <message>
        <location filename="../widgets/experiment_texts.cpp" line="26" />
        <source>Thesis 9.3: a 0.017 rad step of one joint at P1 and P2; rise and settling time, overshoot, oscillation, model order.</source>
        <translation>Thesis 9.3: a 0.017 rad step of one joint at P1 and P2; rise and settling time, overshoot, oscillation, model order.</translation>
    </message>
    <message>
        <location filename="../widgets/experiment_texts.cpp" line="29" />
        <source>Thesis 9.4: ±F simulated along each axis at P3, K = 1000 and 500 (halved gains), both modes; 63 % time constants.</source>
        <translation>Thesis 9.4: ±F simulated along each axis at P3, K = 1000 and 500 (halved gains), both modes; 63 % time constants.</translation>
    </message>
    <message>
        <location filename="../widgets/experiment_texts.cpp" line="32" />
        <source>Thesis 9.5: pushes on the flange along each axis, both ways (scripted on the simulated cell); the deflection following the wrench.</source>
        <translation>Thesis 9.5: pushes on the flange along each axis, both ways (scripted on the simulated cell); the deflection following the wrench.</translation>
    </message>
    <message>
        <location filename="../widgets/experiment_texts.cpp" line="35" />
        <source>Thesis 9.6: the brush motor on and off at P5; noise frequency, mean and deviation per axis, offset shift; then contact with the shoe.</source>
        <translation>Thesis 9.6: the brush motor on and off at P5; noise frequency, mean and deviation per axis, offset shift; then contact with the shoe.</translation>
    </message>
    <message>
        <location filename="../widgets/experiment_texts.cpp" line="45" />
        <source>Axes</source>
        <translation>Axes</translation>
    </message>
    <message>
        <location filename="../widgets/experiment_texts.cpp" line="46" />
        <source>Deflections [m]</source>
        <translation>Deflections [m]</translation>
    </message>
    <message>
        <location filename="../widgets/experiment_texts.cpp" line="47" />
        <source>Controller mode</source>
        <translation>Controller mode</translation>
    </message>
    <message>
        <location filename="../widgets/experiment_texts.cpp" line="48" />
        <source>Stiffness K [N/m]</source>
        <translation>Stiffness K [N/m]</translation>
    </message>
    <message>
        <location filename="../widgets/experiment_texts.cpp" line="49" />
        <source>Each level [s]</source>
        <translation>Each level [s]</translation>
    </message>
    <message>
        <location filename="../widgets/experiment_texts.cpp" line="50" />
        <source>Averaged [s]</source>
        <translation>Averaged [s]</translation>
    </message>
    <message>
        <location filename="../widgets/experiment_texts.cpp" line="51" />
        <source>Poses</source>
        <translation>Poses</translation>
    </message>
    <message>
        <location filename="../widgets/experiment_texts.cpp" line="52" />
        <source>Joint</source>
        <translation>Joint</translation>
    </message>
    <message>
        <location filename="../widgets/experiment_texts.cpp" line="53" />
        <source>Step [rad]</source>
        <translation>Step [rad]</translation>
    </message>
    <message>
        <location filename="../widgets/experiment_texts.cpp" line="54" />
        <source>Before the step [s]</source>
        <translation>Before the step [s]</translation>
    </message>
    <message>
        <location filename="../widgets/experiment_texts.cpp" line="55" />
        <source>After the step [s]</source>
        <translation>After the step [s]</translation>
    </message>
    <message>
        <location filename="../widgets/experiment_texts.cpp" line="56" />
        <source>Highest model order</source>
        <translation>Highest model order</translation>
    </message>
    <message>
        <location filename="../widgets/experiment_texts.cpp" line="57" />
        <source>Push [N]</source>
        <translation>Push [N]</translation>
    </message>
    <message>
        <location filename="../widgets/experiment_texts.cpp" line="58" />
        <source>Rise and fall [s]</source>
        <translation>Rise and fall [s]</translation>
    </message>
    <message>
        <location filename="../widgets/experiment_texts.cpp" line="59" />
        <source>Push held [s]</source>
        <translation>Push held [s]</translation>
    </message>
    <message>
        <location filename="../widgets/experiment_texts.cpp" line="60" />
        <source>Between pushes [s]</source>
        <translation>Between pushes [s]</translation>
    </message>
    <message>
        <location filename="../widgets/experiment_texts.cpp" line="61" />
        <source>Cases</source>
        <translation>Cases</translation>
    </message>
    <message>
        <location filename="../widgets/experiment_texts.cpp" line="62" />
        <source>Force [N]</source>
        <translation>Force [N]</translation>
    </message>
    <message>
        <location filename="../widgets/experiment_texts.cpp" line="63" />
        <source>Before the first step [s]</source>
        <translation>Before the first step [s]</translation>
    </message>
    <message>
        <location filename="../widgets/experiment_texts.cpp" line="64" />
        <source>Rests [rad]</source>
        <translation>Rests [rad]</translation>
    </message>
    <message>
        <location filename="../widgets/experiment_texts.cpp" line="65" />
        <source>Speed (fraction of v_max)</source>
        <translation>Speed (fraction of v_max)</translation>
    </message>
    <message>
        <location filename="../widgets/experiment_texts.cpp" line="66" />
        <source>Each rest [s]</source>
        <translation>Each rest [s]</translation>
    </message>
    <message>
        <location filename="../widgets/experiment_texts.cpp" line="67" />
        <source>Settling left out [s]</source>
        <translation>Settling left out [s]</translation>
    </message>
    <message>
        <location filename="../widgets/experiment_texts.cpp" line="68" />
        <source>Spectral peaks</source>
        <translation>Spectral peaks</translation>
    </message>
    <message>
        <location filename="../widgets/experiment_texts.cpp" line="69" />
        <source>Motor on at [s]</source>
        <translation>Motor on at [s]</translation>
    </message>
    <message>
        <location filename="../widgets/experiment_texts.cpp" line="70" />
        <source>Motor off at [s]</source>
        <translation>Motor off at [s]</translation>
    </message>
    <message>
        <location filename="../widgets/experiment_texts.cpp" line="71" />
        <source>Recorded after off [s]</source>
        <translation>Recorded after off [s]</translation>
    </message>
    <message>
        <location filename="../widgets/experiment_texts.cpp" line="72" />
        <source>Spin-up left out [s]</source>
        <translation>Spin-up left out [s]</translation>
    </message>
    <message>
        <location filename="../widgets/experiment_texts.cpp" line="73" />
        <source>Contact pose [rad]</source>
        <translation>Contact pose [rad]</translation>
    </message>
    <message>
        <location filename="../widgets/experiment_texts.cpp" line="74" />
        <source>On the shoe [s]</source>
        <translation>On the shoe [s]</translation>
    </message>
    <message>
        <location filename="../widgets/experiment_texts.cpp" line="84" />
        <source>K of the translations (K_p scaled by K/1000)</source>
        <translation>K of the translations (K_p scaled by K/1000)</translation>
    </message>
    <message>
        <location filename="../widgets/experiment_texts.cpp" line="89" />
        <source>the axes, in turn</source>
        <translation>the axes, in turn</translation>
    </message>
    <message>
        <location filename="../widgets/experiment_texts.cpp" line="90" />
        <source>the steps of x_d along each axis [m]</source>
        <translation>the steps of x_d along each axis [m]</translation>
    </message>
    <message>
        <location filename="../widgets/experiment_texts.cpp" line="91" />
        <source>the controller mode</source>
        <translation>the controller mode</translation>
    </message>
    <message>
        <location filename="../widgets/experiment_texts.cpp" line="92" />
        <source>K of the translations</source>
        <translation>K of the translations</translation>
    </message>
    <message>
        <location filename="../widgets/experiment_texts.cpp" line="93" />
        <source>each level [s]</source>
        <translation>each level [s]</translation>
    </message>
    <message>
        <location filename="../widgets/experiment_texts.cpp" line="94" />
        <source>the last part of each level, averaged [s]</source>
        <translation>the last part of each level, averaged [s]</translation>
    </message>
    <message>
        <location filename="../widgets/experiment_texts.cpp" line="95" />
        <source>the poses, in turn</source>
        <translation>the poses, in turn</translation>
    </message>
    <message>
        <location filename="../widgets/experiment_texts.cpp" line="96" />
        <source>the stepped joint, 1–7</source>
        <translation>the stepped joint, 1–7</translation>
    </message>
    <message>
        <location filename="../widgets/experiment_texts.cpp" line="97" />
        <source>the step: at most one period's travel at v_max</source>
        <translation>the step: at most one period's travel at v_max</translation>
    </message>
    <message>
        <location filename="../widgets/experiment_texts.cpp" line="98" />
        <source>holding before the step [s]</source>
        <translation>holding before the step [s]</translation>
    </message>
    <message>
        <location filename="../widgets/experiment_texts.cpp" line="99" />
        <source>recorded after the step [s]</source>
        <translation>recorded after the step [s]</translation>
    </message>
    <message>
        <location filename="../widgets/experiment_texts.cpp" line="100" />
        <source>the highest model order tried</source>
        <translation>the highest model order tried</translation>
    </message>
    <message>
        <location filename="../widgets/experiment_texts.cpp" line="101" />
        <source>the scripted push's force [N]</source>
        <translation>the scripted push's force [N]</translation>
    </message>
    <message>
        <location filename="../widgets/experiment_texts.cpp" line="102" />
        <source>the push's rise and fall [s]</source>
        <translation>the push's rise and fall [s]</translation>
    </message>
    <message>
        <location filename="../widgets/experiment_texts.cpp" line="103" />
        <source>the push held [s]</source>
        <translation>the push held [s]</translation>
    </message>
    <message>
        <location filename="../widgets/experiment_texts.cpp" line="104" />
        <source>released, between pushes [s]</source>
        <translation>released, between pushes [s]</translation>
    </message>
    <message>
        <location filename="../widgets/experiment_texts.cpp" line="105" />
        <source>mode-K: translational stiffness K [N/m]; the thesis mode's K_p scaled by K/1000</source>
        <translation>mode-K: translational stiffness K [N/m]; the thesis mode's K_p scaled by K/1000</translation>
    </message>
    <message>
        <location filename="../widgets/experiment_texts.cpp" line="106" />
        <source>the simulated force [N]</source>
        <translation>the simulated force [N]</translation>
    </message>
    <message>
        <location filename="../widgets/experiment_texts.cpp" line="107" />
        <source>before the first step [s]</source>
        <translation>before the first step [s]</translation>
    </message>
    <message>
        <location filename="../widgets/experiment_texts.cpp" line="108" />
        <source>T1's rests, 7 joints each, in order</source>
        <translation>T1's rests, 7 joints each, in order</translation>
    </message>
    <message>
        <location filename="../widgets/experiment_texts.cpp" line="109" />
        <source>of v_max, every move</source>
        <translation>of v_max, every move</translation>
    </message>
    <message>
        <location filename="../widgets/experiment_texts.cpp" line="110" />
        <source>each rest [s]</source>
        <translation>each rest [s]</translation>
    </message>
    <message>
        <location filename="../widgets/experiment_texts.cpp" line="111" />
        <source>left out of the rest statistics after arriving [s]</source>
        <translation>left out of the rest statistics after arriving [s]</translation>
    </message>
    <message>
        <location filename="../widgets/experiment_texts.cpp" line="112" />
        <source>spectral peaks reported per joint</source>
        <translation>spectral peaks reported per joint</translation>
    </message>
    <message>
        <location filename="../widgets/experiment_texts.cpp" line="113" />
        <source>motor on at [s]</source>
        <translation>motor on at [s]</translation>
    </message>
    <message>
        <location filename="../widgets/experiment_texts.cpp" line="114" />
        <source>motor off at [s], after on_s + 1</source>
        <translation>motor off at [s], after on_s + 1</translation>
    </message>
    <message>
        <location filename="../widgets/experiment_texts.cpp" line="115" />
        <source>recorded after switching off [s]</source>
        <translation>recorded after switching off [s]</translation>
    </message>
    <message>
        <location filename="../widgets/experiment_texts.cpp" line="116" />
        <source>left out after switching on [s]</source>
        <translation>left out after switching on [s]</translation>
    </message>
    <message>
        <location filename="../widgets/experiment_texts.cpp" line="117" />
        <source>the brush on the shoe's vamp</source>
        <translation>the brush on the shoe's vamp</translation>
    </message>
    <message>
        <location filename="../widgets/experiment_texts.cpp" line="118" />
        <source>the brush running on the shoe [s]; 0 skips the contact</source>
        <translation>the brush running on the shoe [s]; 0 skips the contact</translation>
    </message>
    <message>
        <location filename="../widgets/link_texts.cpp" line="12" />
        <source>KUKA FRI client (version to be detected)</source>
        <translation>KUKA FRI client (version to be detected)</translation>
    </message>
    <message>
        <location filename="../widgets/link_texts.cpp" line="13" />
        <source>KUKA FRI %1 client (detected from %2)</source>
        <translation>KUKA FRI %1 client (detected from %2)</translation>
    </message>
    <message>
        <location filename="../widgets/link_texts.cpp" line="15" />
        <source>KUKA FRI %1 client</source>
        <translation>KUKA FRI %1 client</translation>
    </message>
    <message>
        <location filename="../widgets/link_texts.cpp" line="16" />
        <source>%1 on port %2</source>
        <translation>%1 on port %2</translation>
    </message>
    <message>
        <location filename="../widgets/link_texts.cpp" line="19" />
        <source>, controller %1 (no session yet)</source>
        <translation>, controller %1 (no session yet)</translation>
    </message>
    <message>
        <location filename="../widgets/link_texts.cpp" line="20" />
        <source>, controller %1</source>
        <translation>, controller %1</translation>
    </message>
    <message>
        <location filename="../widgets/link_texts.cpp" line="35" />
        <source>1 datagram from %1</source>
        <translation>1 datagram from %1</translation>
    </message>
    <message>
        <location filename="../widgets/link_texts.cpp" line="35" />
        <source>%1 datagrams from %2</source>
        <translation>%1 datagrams from %2</translation>
    </message>
    <message>
        <location filename="../widgets/link_texts.cpp" line="40" />
        <source> (and other ports)</source>
        <translation> (and other ports)</translation>
    </message>
    <message>
        <location filename="../widgets/link_texts.cpp" line="42" />
        <source>FRI 1.15 or 2.7</source>
        <translation>FRI 1.15 or 2.7</translation>
    </message>
    <message>
        <location filename="../widgets/link_texts.cpp" line="52" />
        <source>none an %1 monitoring message</source>
        <translation>none an %1 monitoring message</translation>
    </message>
    <message>
        <location filename="../widgets/link_texts.cpp" line="53" />
        <source>%1 not an %2 monitoring message</source>
        <translation>%1 not an %2 monitoring message</translation>
    </message>
    <message>
        <location filename="../widgets/link_texts.cpp" line="54" />
        <source>all decodable as both 1.15 and 2.7 (none taken)</source>
        <translation>all decodable as both 1.15 and 2.7 (none taken)</translation>
    </message>
    <message>
        <location filename="../widgets/link_texts.cpp" line="55" />
        <source>%1 decodable as both 1.15 and 2.7 (not taken)</source>
        <translation>%1 decodable as both 1.15 and 2.7 (not taken)</translation>
    </message>
    <message>
        <location filename="../widgets/link_texts.cpp" line="56" />
        <source>all without connectionInfo</source>
        <translation>all without connectionInfo</translation>
    </message>
    <message>
        <location filename="../widgets/link_texts.cpp" line="56" />
        <source>%1 without connectionInfo</source>
        <translation>%1 without connectionInfo</translation>
    </message>
    <message>
        <location filename="../widgets/link_texts.cpp" line="57" />
        <source>all IDLE (the controller's FRI session has not started)</source>
        <translation>all IDLE (the controller's FRI session has not started)</translation>
    </message>
    <message>
        <location filename="../widgets/link_texts.cpp" line="57" />
        <source>%1 IDLE before a session</source>
        <translation>%1 IDLE before a session</translation>
    </message>
    <message>
        <location filename="../widgets/link_texts.cpp" line="60" />
        <source>they look like FRI 2.7 (length + CRC-32 framing)</source>
        <translation>they look like FRI 2.7 (length + CRC-32 framing)</translation>
    </message>
    <message>
        <location filename="../widgets/link_texts.cpp" line="61" />
        <source>%1 of them look like FRI 2.7 (length + CRC-32 framing)</source>
        <translation>%1 of them look like FRI 2.7 (length + CRC-32 framing)</translation>
    </message>
    <message>
        <location filename="../widgets/link_texts.cpp" line="62" />
        <source>they decode as FRI 1.15 (bare protobuf, no framing)</source>
        <translation>they decode as FRI 1.15 (bare protobuf, no framing)</translation>
    </message>
    <message>
        <location filename="../widgets/link_texts.cpp" line="63" />
        <source>%1 of them decode as FRI 1.15 (bare protobuf, no framing)</source>
        <translation>%1 of them decode as FRI 1.15 (bare protobuf, no framing)</translation>
    </message>
    <message>
        <location filename="../widgets/link_texts.cpp" line="65" />
        <source>: try --fri %1 or --fri auto</source>
        <translation>: try --fri %1 or --fri auto</translation>
    </message>
    <message>
        <location filename="../widgets/link_texts.cpp" line="73" />
        <source> refused: not the session's controller %1</source>
        <translation> refused: not the session's controller %1</translation>
    </message>
    <message>
        <location filename="../widgets/link_texts.cpp" line="74" />
        <source> refused: not the controller %1</source>
        <translation> refused: not the controller %1</translation>
    </message>
    <message>
        <location filename="../widgets/run_texts.cpp" line="32" />
        <source>a stop is latched (emergency stop or drives off): release and reset it first</source>
        <translation>a stop is latched (emergency stop or drives off): release and reset it first</translation>
    </message>
    <message>
        <location filename="../widgets/run_texts.cpp" line="33" />
        <source>a stop is latched (%1): acknowledge it first</source>
        <translation>a stop is latched (%1): acknowledge it first</translation>
    </message>
    <message>
        <location filename="../widgets/run_texts.cpp" line="34" />
        <source>no one to confirm it (a move must be confirmed before the robot moves)</source>
        <translation>no one to confirm it (a move must be confirmed before the robot moves)</translation>
    </message>
    <message>
        <location filename="../widgets/run_texts.cpp" line="35" />
        <source>not confirmed</source>
        <translation>not confirmed</translation>
    </message>
    <message>
        <location filename="../widgets/run_texts.cpp" line="36" />
        <source>a stop was latched while the question was open: %1</source>
        <translation>a stop was latched while the question was open: %1</translation>
    </message>
    <message>
        <location filename="../widgets/run_texts.cpp" line="37" />
        <source>aborted by the operator</source>
        <translation>aborted by the operator</translation>
    </message>
    <message>
        <location filename="../widgets/run_texts.cpp" line="38" />
        <source>the link ended: %1</source>
        <translation>the link ended: %1</translation>
    </message>
    <message>
        <location filename="../widgets/run_texts.cpp" line="39" />
        <source>link ended: %1</source>
        <translation>link ended: %1</translation>
    </message>
    <message>
        <location filename="../widgets/run_texts.cpp" line="40" />
        <source>stopped: %1</source>
        <translation>stopped: %1</translation>
    </message>
    <message>
        <location filename="../widgets/run_texts.cpp" line="41" />
        <source>cannot record: %1</source>
        <translation>cannot record: %1</translation>
    </message>
    <message>
        <location filename="../widgets/run_texts.cpp" line="42" />
        <source>recording failed: %1</source>
        <translation>recording failed: %1</translation>
    </message>
    <message>
        <location filename="../widgets/run_texts.cpp" line="43" />
        <source>settings: %1</source>
        <translation>settings: %1</translation>
    </message>
    <message>
        <location filename="../widgets/run_texts.cpp" line="44" />
        <source>settings refused: %1</source>
        <translation>settings refused: %1</translation>
    </message>
    <message>
        <location filename="../widgets/run_texts.cpp" line="45" />
        <source>move refused: %1</source>
        <translation>move refused: %1</translation>
    </message>
    <message>
        <location filename="../widgets/run_texts.cpp" line="46" />
        <source>motion refused: %1</source>
        <translation>motion refused: %1</translation>
    </message>
    <message>
        <location filename="../widgets/run_texts.cpp" line="47" />
        <source>the plan has no strokes</source>
        <translation>the plan has no strokes</translation>
    </message>
    <message>
        <location filename="../widgets/run_texts.cpp" line="48" />
        <source>the plan was made for another period</source>
        <translation>the plan was made for another period</translation>
    </message>
    <message>
        <location filename="../widgets/run_texts.cpp" line="49" />
        <source>cleaning settings: %1</source>
        <translation>cleaning settings: %1</translation>
    </message>
    <message>
        <location filename="../widgets/run_texts.cpp" line="50" />
        <source>controller: %1</source>
        <translation>controller: %1</translation>
    </message>
    <message>
        <location filename="../widgets/run_texts.cpp" line="51" />
        <source>not resumed: %1</source>
        <translation>not resumed: %1</translation>
    </message>
    <message>
        <location filename="../widgets/run_texts.cpp" line="52" />
        <source>the shoe was not found where its description has it: %1</source>
        <translation>the shoe was not found where its description has it: %1</translation>
    </message>
    <message>
        <location filename="../widgets/run_texts.cpp" line="53" />
        <source>ended</source>
        <translation>ended</translation>
    </message>
    <message>
        <location filename="../widgets/run_texts.cpp" line="54" />
        <source>refused: a stop is latched (%1): acknowledge first</source>
        <translation>refused: a stop is latched (%1): acknowledge first</translation>
    </message>
    <message>
        <location filename="../widgets/run_texts.cpp" line="56" />
        <source>the move to pose %1: %2</source>
        <translation>the move to pose %1: %2</translation>
    </message>
    <message>
        <location filename="../widgets/run_texts.cpp" line="57" />
        <source>the arm did not come to rest at pose %1</source>
        <translation>the arm did not come to rest at pose %1</translation>
    </message>
    <message>
        <location filename="../widgets/run_texts.cpp" line="59" />
        <source>pose %1 was disturbed in %2 recordings in a row (its force changed by up to %3 N)</source>
        <translation>pose %1 was disturbed in %2 recordings in a row (its force changed by up to %3 N)</translation>
    </message>
    <message>
        <location filename="../widgets/run_texts.cpp" line="63" />
        <source>timed out</source>
        <translation>timed out</translation>
    </message>
    <message>
        <location filename="../widgets/run_texts.cpp" line="71" />
        <source>moving to the start pose</source>
        <translation>moving to the start pose</translation>
    </message>
    <message>
        <location filename="../widgets/run_texts.cpp" line="72" />
        <source>running</source>
        <translation>running</translation>
    </message>
    <message>
        <location filename="../widgets/run_texts.cpp" line="73" />
        <source>plots</source>
        <translation>plots</translation>
    </message>
    <message>
        <location filename="../widgets/run_texts.cpp" line="74" />
        <source>motor off</source>
        <translation>motor off</translation>
    </message>
    <message>
        <location filename="../widgets/run_texts.cpp" line="75" />
        <source>motor on</source>
        <translation>motor on</translation>
    </message>
    <message>
        <location filename="../widgets/run_texts.cpp" line="76" />
        <source>onto the shoe</source>
        <translation>onto the shoe</translation>
    </message>
    <message>
        <location filename="../widgets/run_texts.cpp" line="77" />
        <source>brushing the shoe</source>
        <translation>brushing the shoe</translation>
    </message>
    <message>
        <location filename="../widgets/run_texts.cpp" line="78" />
        <source>axis %1</source>
        <translation>axis %1</translation>
    </message>
    <message>
        <location filename="../widgets/run_texts.cpp" line="79" />
        <source>to %1</source>
        <translation>to %1</translation>
    </message>
    <message>
        <location filename="../widgets/run_texts.cpp" line="81" />
        <source>push the flange along %1</source>
        <translation>push the flange along %1</translation>
    </message>
    <message>
        <location filename="../widgets/run_texts.cpp" line="82" />
        <source>case %1, axis %2</source>
        <translation>case %1, axis %2</translation>
    </message>
    <message>
        <location filename="../widgets/run_texts.cpp" line="83" />
        <source>T1: move %1</source>
        <translation>T1: move %1</translation>
    </message>
    <message>
        <location filename="../widgets/run_texts.cpp" line="94" />
        <source>the parameters file: %1</source>
        <translation>the parameters file: %1</translation>
    </message>
    <message>
        <location filename="../widgets/run_texts.cpp" line="95" />
        <source>expected key=value, got '%1'</source>
        <translation>expected key=value, got '%1'</translation>
    </message>
    <message>
        <location filename="../widgets/run_texts.cpp" line="96" />
        <source>unknown parameter (expected one of: %1)</source>
        <translation>unknown parameter (expected one of: %1)</translation>
    </message>
    <message>
        <location filename="../widgets/run_texts.cpp" line="97" />
        <source>expected one value, not a list</source>
        <translation>expected one value, not a list</translation>
    </message>
    <message>
        <location filename="../widgets/run_texts.cpp" line="98" />
        <source>expected at least one value</source>
        <translation>expected at least one value</translation>
    </message>
    <message>
        <location filename="../widgets/run_texts.cpp" line="100" />
        <source>expected a multiple of %1 values, got %2</source>
        <translation>expected a multiple of %1 values, got %2</translation>
    </message>
    <message>
        <location filename="../widgets/run_texts.cpp" line="102" />
        <source>expected a finite number, got '%1'</source>
        <translation>expected a finite number, got '%1'</translation>
    </message>
    <message>
        <location filename="../widgets/run_texts.cpp" line="104" />
        <source>must be within [%1, %2], got %3</source>
        <translation>must be within [%1, %2], got %3</translation>
    </message>
    <message>
        <location filename="../widgets/run_texts.cpp" line="106" />
        <source>expected a non-empty text</source>
        <translation>expected a non-empty text</translation>
    </message>
    <message>
        <location filename="../widgets/run_texts.cpp" line="107" />
        <source>expected one of %1, got '%2'</source>
        <translation>expected one of %1, got '%2'</translation>
    </message>
    <message>
        <location filename="../widgets/run_texts.cpp" line="118" />
        <source>Run %1 (thesis %2), moving the robot to its start pose first; the robot moves under the procedure's control.</source>
        <translation>Run %1 (thesis %2), moving the robot to its start pose first; the robot moves under the procedure's control.</translation>
    </message>
    <message>
        <location filename="../widgets/run_texts.cpp" line="121" />
        <source>Run %1 (thesis %2); the robot moves under the procedure's control.</source>
        <translation>Run %1 (thesis %2); the robot moves under the procedure's control.</translation>
    </message>
    <message>
        <location filename="../widgets/check_texts.cpp" line="12" />
        <source>Start the FRI application on the smartPAD with this PC as its client (IP and port), then check again.</source>
        <translation>Start the FRI application on the smartPAD with this PC as its client (IP and port), then check again.</translation>
    </message>
    <message>
        <location filename="../widgets/check_texts.cpp" line="14" />
        <source>Check the FRI configuration (setSendPeriodMilliSec) of the robot application.</source>
        <translation>Check the FRI configuration (setSendPeriodMilliSec) of the robot application.</translation>
    </message>
    <message>
        <location filename="../widgets/check_texts.cpp" line="16" />
        <source>Set sendPeriod × receiveMultiplier in the robot application to a period the controller settings allow, or correct the settings.</source>
        <translation>Set sendPeriod × receiveMultiplier in the robot application to a period the controller settings allow, or correct the settings.</translation>
    </message>
    <message>
        <location filename="../widgets/check_texts.cpp" line="18" />
        <source>Look at the smartPAD's FRI messages; a session that ends by itself cannot be commanded.</source>
        <translation>Look at the smartPAD's FRI messages; a session that ends by itself cannot be commanded.</translation>
    </message>
    <message>
        <location filename="../widgets/check_texts.cpp" line="20" />
        <source>Check the network between this PC and the controller (a direct cable, no switch under load) and this PC's load.</source>
        <translation>Check the network between this PC and the controller (a direct cable, no switch under load) and this PC's load.</translation>
    </message>
    <message>
        <location filename="../widgets/check_texts.cpp" line="22" />
        <source>Replies were missing: look at this PC's load and the network; run the check again.</source>
        <translation>Replies were missing: look at this PC's load and the network; run the check again.</translation>
    </message>
    <message>
        <location filename="../widgets/check_texts.cpp" line="24" />
        <source>Run the check on an idle PC, with the real-time priority allowed (ulimit -r), on a direct cable.</source>
        <translation>Run the check on an idle PC, with the real-time priority allowed (ulimit -r), on a direct cable.</translation>
    </message>
    <message>
        <location filename="../widgets/check_texts.cpp" line="26" />
        <source>Run the check while the robot application holds its position (positionHold).</source>
        <translation>Run the check while the robot application holds its position (positionHold).</translation>
    </message>
    <message>
        <location filename="../widgets/check_texts.cpp" line="28" />
        <source>Release the stop and acknowledge it on the smartPAD before commanding.</source>
        <translation>Release the stop and acknowledge it on the smartPAD before commanding.</translation>
    </message>
    <message>
        <location filename="../widgets/check_texts.cpp" line="30" />
        <source>Check the robot application's FRI configuration.</source>
        <translation>Check the robot application's FRI configuration.</translation>
    </message>
    <message>
        <location filename="../widgets/check_texts.cpp" line="32" />
        <source>Keep the mode selector in one position while the cell runs.</source>
        <translation>Keep the mode selector in one position while the cell runs.</translation>
    </message>
    <message>
        <location filename="../widgets/check_texts.cpp" line="34" />
        <source>Switch to AUT for the cell's runs (T1 is fine for a first careful motion).</source>
        <translation>Switch to AUT for the cell's runs (T1 is fine for a first careful motion).</translation>
    </message>
    <message>
        <location filename="../widgets/check_texts.cpp" line="36" />
        <source>Switch the drives on (the robot application's motion enables them) and check again.</source>
        <translation>Switch the drives on (the robot application's motion enables them) and check again.</translation>
    </message>
    <message>
        <location filename="../widgets/check_texts.cpp" line="38" />
        <source>Use positionHold with a PositionControlMode (or JointImpedanceControlMode) in the robot application.</source>
        <translation>Use positionHold with a PositionControlMode (or JointImpedanceControlMode) in the robot application.</translation>
    </message>
    <message>
        <location filename="../widgets/check_texts.cpp" line="40" />
        <source>Move the robot away from the limit on the smartPAD (or with the console's limit recovery).</source>
        <translation>Move the robot away from the limit on the smartPAD (or with the console's limit recovery).</translation>
    </message>
    <message>
        <location filename="../widgets/check_texts.cpp" line="42" />
        <source>Start from a pose farther from the limits (the cell's P3).</source>
        <translation>Start from a pose farther from the limits (the cell's P3).</translation>
    </message>
    <message>
        <location filename="../widgets/check_texts.cpp" line="44" />
        <source>Add EStop.SmartPad, EStop.ExternalA/B and EStop.Partner to the FRI I/O configuration.</source>
        <translation>Add EStop.SmartPad, EStop.ExternalA/B and EStop.Partner to the FRI I/O configuration.</translation>
    </message>
    <message>
        <location filename="../widgets/check_texts.cpp" line="46" />
        <source>Release it (or fit the partner jumper plug) and acknowledge on the smartPAD.</source>
        <translation>Release it (or fit the partner jumper plug) and acknowledge on the smartPAD.</translation>
    </message>
    <message>
        <location filename="../widgets/check_texts.cpp" line="48" />
        <source>Add IOBox.Terminals to the FRI I/O configuration.</source>
        <translation>Add IOBox.Terminals to the FRI I/O configuration.</translation>
    </message>
    <message>
        <location filename="../widgets/check_texts.cpp" line="50" />
        <source>Check the I/O box's wiring against io/io-box.yaml of the resources (resources/ in the source tree, /usr/share/capek/ installed).</source>
        <translation>Check the I/O box's wiring against io/io-box.yaml of the resources (resources/ in the source tree, /usr/share/capek/ installed).</translation>
    </message>
    <message>
        <location filename="../widgets/check_texts.cpp" line="52" />
        <source>Switch the brush output off on the smartPAD.</source>
        <translation>Switch the brush output off on the smartPAD.</translation>
    </message>
    <message>
        <location filename="../widgets/check_texts.cpp" line="54" />
        <source>Check the controller's time synchronisation (NTP) and its load; compare the smartPAD's FRI jitter.</source>
        <translation>Check the controller's time synchronisation (NTP) and its load; compare the smartPAD's FRI jitter.</translation>
    </message>
    <message>
        <location filename="../widgets/check_texts.cpp" line="56" />
        <source>Check which tool is mounted, or run `capek calibrate --tool %1 --out FILE --robot HOST` and use the calibrated file.</source>
        <translation>Check which tool is mounted, or run `capek calibrate --tool %1 --out FILE --robot HOST` and use the calibrated file.</translation>
    </message>
</context>
<context>
    <name>capek::console::ArmView</name>
    <message>
        <location filename="../widgets/arm_view.cpp" line="193" />
        <source>3D view: no OpenGL on this display</source>
        <translation>3D view: no OpenGL on this display</translation>
    </message>
</context>
<context>
    <name>capek::console::BrushPanel</name>
    <message>
        <location filename="../widgets/brush_panel.cpp" line="42" />
        <location filename="../widgets/brush_panel.cpp" line="71" />
        <source>Brush motor</source>
        <translation>Brush motor</translation>
    </message>
    <message>
        <location filename="../widgets/brush_panel.cpp" line="43" />
        <source>Start the brush motor? It runs until you switch it off (or a stop switches it off); the arm does not move. Keep clear of the brush.</source>
        <translation>Start the brush motor? It runs until you switch it off (or a stop switches it off); the arm does not move. Keep clear of the brush.</translation>
    </message>
    <message>
        <location filename="../widgets/brush_panel.cpp" line="52" />
        <source>Refused: %1</source>
        <translation>Refused: %1</translation>
    </message>
    <message>
        <location filename="../widgets/brush_panel.cpp" line="72" />
        <source>The brush motor's output on the robot; switching on asks first and is refused while stopped</source>
        <translation>The brush motor's output on the robot; switching on asks first and is refused while stopped</translation>
    </message>
    <message>
        <location filename="../widgets/brush_panel.cpp" line="73" />
        <source>What the console asks of the output</source>
        <translation>What the console asks of the output</translation>
    </message>
    <message>
        <location filename="../widgets/brush_panel.cpp" line="74" />
        <source>What the robot reports on the output</source>
        <translation>What the robot reports on the output</translation>
    </message>
    <message>
        <location filename="../widgets/brush_panel.cpp" line="75" />
        <source>From the strongest line of the force spectrum: the brush's unbalance shakes fx</source>
        <translation>From the strongest line of the force spectrum: the brush's unbalance shakes fx</translation>
    </message>
    <message>
        <location filename="../widgets/brush_panel.cpp" line="76" />
        <source>The spread of the measured fx over the last 2 s</source>
        <translation>The spread of the measured fx over the last 2 s</translation>
    </message>
    <message>
        <location filename="../widgets/brush_panel.cpp" line="77" />
        <source>The loop's notch filter on the wrench, at the brush's frequency</source>
        <translation>The loop's notch filter on the wrench, at the brush's frequency</translation>
    </message>
    <message>
        <location filename="../widgets/brush_panel.cpp" line="78" />
        <source>The simulation's own rotor speed, to compare the estimate with</source>
        <translation>The simulation's own rotor speed, to compare the estimate with</translation>
    </message>
    <message>
        <location filename="../widgets/brush_panel.cpp" line="91" />
        <source>Speed from the force spectrum: —</source>
        <translation>Speed from the force spectrum: —</translation>
    </message>
    <message>
        <location filename="../widgets/brush_panel.cpp" line="92" />
        <source>Force noise: —</source>
        <translation>Force noise: —</translation>
    </message>
    <message>
        <location filename="../widgets/brush_panel.cpp" line="103" />
        <source>Speed from the force spectrum: %1 rpm (%2 Hz, %3 N)</source>
        <translation>Speed from the force spectrum: %1 rpm (%2 Hz, %3 N)</translation>
    </message>
    <message>
        <location filename="../widgets/brush_panel.cpp" line="108" />
        <source>Speed from the force spectrum: no brush line</source>
        <translation>Speed from the force spectrum: no brush line</translation>
    </message>
    <message>
        <location filename="../widgets/brush_panel.cpp" line="109" />
        <source>Force noise (fx, σ over 2 s): %1 N</source>
        <translation>Force noise (fx, σ over 2 s): %1 N</translation>
    </message>
    <message>
        <location filename="../widgets/brush_panel.cpp" line="115" />
        <source>Switch brush OFF</source>
        <translation>Switch brush OFF</translation>
    </message>
    <message>
        <location filename="../widgets/brush_panel.cpp" line="115" />
        <source>Switch brush ON…</source>
        <translation>Switch brush ON…</translation>
    </message>
    <message>
        <location filename="../widgets/brush_panel.cpp" line="119" />
        <source>Commanded output: %1</source>
        <translation>Commanded output: %1</translation>
    </message>
    <message>
        <location filename="../widgets/brush_panel.cpp" line="119" />
        <location filename="../widgets/brush_panel.cpp" line="120" />
        <source>on</source>
        <translation>on</translation>
    </message>
    <message>
        <location filename="../widgets/brush_panel.cpp" line="119" />
        <location filename="../widgets/brush_panel.cpp" line="120" />
        <source>off</source>
        <translation>off</translation>
    </message>
    <message>
        <location filename="../widgets/brush_panel.cpp" line="120" />
        <source>Reported by the robot: %1</source>
        <translation>Reported by the robot: %1</translation>
    </message>
    <message>
        <location filename="../widgets/brush_panel.cpp" line="125" />
        <source>stated delay %1 ms</source>
        <translation>stated delay %1 ms</translation>
    </message>
    <message>
        <location filename="../widgets/brush_panel.cpp" line="127" />
        <source>Notch filter: — (the console's loop is not running)</source>
        <translation>Notch filter: — (the console's loop is not running)</translation>
    </message>
    <message>
        <location filename="../widgets/brush_panel.cpp" line="129" />
        <source>Notch filter: inactive (brush off or notch disabled); centre %1 Hz, %2</source>
        <translation>Notch filter: inactive (brush off or notch disabled); centre %1 Hz, %2</translation>
    </message>
    <message>
        <location filename="../widgets/brush_panel.cpp" line="133" />
        <source>Notch filter: active at %1 Hz, tracking the brush at %2 Hz (%3 N); %4</source>
        <translation>Notch filter: active at %1 Hz, tracking the brush at %2 Hz (%3 N); %4</translation>
    </message>
    <message>
        <location filename="../widgets/brush_panel.cpp" line="139" />
        <source>Notch filter: active at %1 Hz, brush frequency not tracked yet; %2</source>
        <translation>Notch filter: active at %1 Hz, brush frequency not tracked yet; %2</translation>
    </message>
    <message>
        <location filename="../widgets/brush_panel.cpp" line="142" />
        <source>Simulated rotor speed (for comparison): %1 rpm</source>
        <translation>Simulated rotor speed (for comparison): %1 rpm</translation>
    </message>
</context>
<context>
    <name>capek::console::CalibrationWizard</name>
    <message>
        <location filename="../widgets/calibration_wizard.cpp" line="155" />
        <source>Baseline file</source>
        <translation>Baseline file</translation>
    </message>
    <message>
        <location filename="../widgets/calibration_wizard.cpp" line="156" />
        <source>Calibration baselines (*.json)</source>
        <translation>Calibration baselines (*.json)</translation>
    </message>
    <message>
        <location filename="../widgets/calibration_wizard.cpp" line="242" />
        <source>Tool calibration</source>
        <translation>Tool calibration</translation>
    </message>
    <message>
        <location filename="../widgets/calibration_wizard.cpp" line="243" />
        <source>Start</source>
        <translation>Start</translation>
    </message>
    <message>
        <location filename="../widgets/calibration_wizard.cpp" line="245" />
        <source>&lt; Back</source>
        <translation>&lt; Back</translation>
    </message>
    <message>
        <location filename="../widgets/calibration_wizard.cpp" line="246" />
        <source>Next &gt;</source>
        <translation>Next &gt;</translation>
    </message>
    <message>
        <location filename="../widgets/calibration_wizard.cpp" line="247" />
        <source>Finish</source>
        <translation>Finish</translation>
    </message>
    <message>
        <location filename="../widgets/calibration_wizard.cpp" line="249" />
        <source>Cancel</source>
        <translation>Cancel</translation>
    </message>
    <message>
        <location filename="../widgets/calibration_wizard.cpp" line="249" />
        <location filename="../widgets/calibration_wizard.cpp" line="397" />
        <location filename="../widgets/calibration_wizard.cpp" line="497" />
        <source>Close</source>
        <translation>Close</translation>
    </message>
    <message>
        <location filename="../widgets/calibration_wizard.cpp" line="250" />
        <source>Calibrate the tool's weight</source>
        <translation>Calibrate the tool's weight</translation>
    </message>
    <message>
        <location filename="../widgets/calibration_wizard.cpp" line="251" />
        <source>Mass, centre of mass and wrench offset from the wrench at still poses</source>
        <translation>Mass, centre of mass and wrench offset from the wrench at still poses</translation>
    </message>
    <message>
        <location filename="../widgets/calibration_wizard.cpp" line="252" />
        <source>Poses:</source>
        <translation>Poses:</translation>
    </message>
    <message>
        <location filename="../widgets/calibration_wizard.cpp" line="253" />
        <source>Brush motor:</source>
        <translation>Brush motor:</translation>
    </message>
    <message>
        <location filename="../widgets/calibration_wizard.cpp" line="254" />
        <source>off (the weight only)</source>
        <translation>off (the weight only)</translation>
    </message>
    <message>
        <location filename="../widgets/calibration_wizard.cpp" line="255" />
        <source>on (needs a baseline)</source>
        <translation>on (needs a baseline)</translation>
    </message>
    <message>
        <location filename="../widgets/calibration_wizard.cpp" line="256" />
        <source>off, then on (the weight and the motor's shift)</source>
        <translation>off, then on (the weight and the motor's shift)</translation>
    </message>
    <message>
        <location filename="../widgets/calibration_wizard.cpp" line="257" />
        <source>Baseline (optional):</source>
        <translation>Baseline (optional):</translation>
    </message>
    <message>
        <location filename="../widgets/calibration_wizard.cpp" line="258" />
        <source>a file from capek calibrate --mount none</source>
        <translation>a file from capek calibrate --mount none</translation>
    </message>
    <message>
        <location filename="../widgets/calibration_wizard.cpp" line="259" />
        <source>Browse…</source>
        <translation>Browse…</translation>
    </message>
    <message>
        <location filename="../widgets/calibration_wizard.cpp" line="260" />
        <source>Keep the current tool's flange part; the rest is the brush motor</source>
        <translation>Keep the current tool's flange part; the rest is the brush motor</translation>
    </message>
    <message>
        <location filename="../widgets/calibration_wizard.cpp" line="261" />
        <source>Calibrating</source>
        <translation>Calibrating</translation>
    </message>
    <message>
        <location filename="../widgets/calibration_wizard.cpp" line="262" />
        <source>Every move is confirmed first; the estimate appears from the sixth pose</source>
        <translation>Every move is confirmed first; the estimate appears from the sixth pose</translation>
    </message>
    <message>
        <location filename="../widgets/calibration_wizard.cpp" line="263" />
        <source>Abort (the robot holds)</source>
        <translation>Abort (the robot holds)</translation>
    </message>
    <message>
        <location filename="../widgets/calibration_wizard.cpp" line="265" />
        <source>Pose</source>
        <translation>Pose</translation>
    </message>
    <message>
        <location filename="../widgets/calibration_wizard.cpp" line="265" />
        <source>Brush</source>
        <translation>Brush</translation>
    </message>
    <message>
        <location filename="../widgets/calibration_wizard.cpp" line="265" />
        <source>State</source>
        <translation>State</translation>
    </message>
    <message>
        <location filename="../widgets/calibration_wizard.cpp" line="265" />
        <source>Attempts</source>
        <translation>Attempts</translation>
    </message>
    <message>
        <location filename="../widgets/calibration_wizard.cpp" line="265" />
        <source>Residual force [N]</source>
        <translation>Residual force [N]</translation>
    </message>
    <message>
        <location filename="../widgets/calibration_wizard.cpp" line="265" />
        <source>Residual moment [N·m]</source>
        <translation>Residual moment [N·m]</translation>
    </message>
    <message>
        <location filename="../widgets/calibration_wizard.cpp" line="266" />
        <source>Result</source>
        <translation>Result</translation>
    </message>
    <message>
        <location filename="../widgets/calibration_wizard.cpp" line="267" />
        <source>The calibrated tool beside the tool the controller uses now</source>
        <translation>The calibrated tool beside the tool the controller uses now</translation>
    </message>
    <message>
        <location filename="../widgets/calibration_wizard.cpp" line="269" />
        <source>Current: %1</source>
        <translation>Current: %1</translation>
    </message>
    <message>
        <location filename="../widgets/calibration_wizard.cpp" line="269" />
        <source>Calibrated</source>
        <translation>Calibrated</translation>
    </message>
    <message>
        <location filename="../widgets/calibration_wizard.cpp" line="270" />
        <source>Save tool file…</source>
        <translation>Save tool file…</translation>
    </message>
    <message>
        <location filename="../widgets/calibration_wizard.cpp" line="271" />
        <source>Apply to the controller</source>
        <translation>Apply to the controller</translation>
    </message>
    <message>
        <location filename="../widgets/calibration_wizard.cpp" line="281" />
        <source>&lt;p&gt;The arm moves the tool to &lt;b&gt;%1 orientations&lt;/b&gt; around one point above the shoe stand, waits until it is still and records the wrench at each pose for a second. From these the console finds the tool's mass, centre of mass and the wrench offset, and, with the brush motor running, the motor's switch-on shift. This takes about &lt;b&gt;%2 min&lt;/b&gt;.&lt;/p&gt;&lt;p&gt;&lt;b&gt;The arm moves.&lt;/b&gt; Before every move the target pose is shown in blue in the 3D view and you are asked to confirm. Mount the tool and keep it &lt;b&gt;free&lt;/b&gt;: nothing may touch the tool, the brush or the cable during the recordings (a disturbed recording is repeated).&lt;/p&gt;&lt;p&gt;Abort or Cancel at any step: the robot holds where it is under a latched stop (Acknowledge to continue).&lt;/p&gt;</source>
        <translation>&lt;p&gt;The arm moves the tool to &lt;b&gt;%1 orientations&lt;/b&gt; around one point above the shoe stand, waits until it is still and records the wrench at each pose for a second. From these the console finds the tool's mass, centre of mass and the wrench offset, and, with the brush motor running, the motor's switch-on shift. This takes about &lt;b&gt;%2 min&lt;/b&gt;.&lt;/p&gt;&lt;p&gt;&lt;b&gt;The arm moves.&lt;/b&gt; Before every move the target pose is shown in blue in the 3D view and you are asked to confirm. Mount the tool and keep it &lt;b&gt;free&lt;/b&gt;: nothing may touch the tool, the brush or the cable during the recordings (a disturbed recording is repeated).&lt;/p&gt;&lt;p&gt;Abort or Cancel at any step: the robot holds where it is under a latched stop (Acknowledge to continue).&lt;/p&gt;</translation>
    </message>
    <message>
        <location filename="../widgets/calibration_wizard.cpp" line="332" />
        <source>A stop is latched: acknowledge it first</source>
        <translation>A stop is latched: acknowledge it first</translation>
    </message>
    <message>
        <location filename="../widgets/calibration_wizard.cpp" line="333" />
        <source>An experiment is running</source>
        <translation>An experiment is running</translation>
    </message>
    <message>
        <location filename="../widgets/calibration_wizard.cpp" line="338" />
        <location filename="../widgets/calibration_wizard.cpp" line="346" />
        <source>Baseline: %1</source>
        <translation>Baseline: %1</translation>
    </message>
    <message>
        <location filename="../widgets/calibration_wizard.cpp" line="343" />
        <source>No calibration poses from here: %1</source>
        <translation>No calibration poses from here: %1</translation>
    </message>
    <message>
        <location filename="../widgets/calibration_wizard.cpp" line="353" />
        <source>Baseline: %1 poses, apparent mass %2 kg (the arm's model error), subtracted</source>
        <translation>Baseline: %1 poses, apparent mass %2 kg (the arm's model error), subtracted</translation>
    </message>
    <message>
        <location filename="../widgets/calibration_wizard.cpp" line="357" />
        <source>No baseline: the arm's model error (about 1 % of the mass) stays in the result</source>
        <translation>No baseline: the arm's model error (about 1 % of the mass) stays in the result</translation>
    </message>
    <message>
        <location filename="../widgets/calibration_wizard.cpp" line="377" />
        <location filename="../widgets/calibration_wizard.cpp" line="420" />
        <location filename="../widgets/calibration_wizard.cpp" line="426" />
        <location filename="../widgets/calibration_wizard.cpp" line="459" />
        <location filename="../widgets/calibration_wizard.cpp" line="477" />
        <source>on</source>
        <translation>on</translation>
    </message>
    <message>
        <location filename="../widgets/calibration_wizard.cpp" line="377" />
        <location filename="../widgets/calibration_wizard.cpp" line="420" />
        <location filename="../widgets/calibration_wizard.cpp" line="426" />
        <location filename="../widgets/calibration_wizard.cpp" line="459" />
        <location filename="../widgets/calibration_wizard.cpp" line="477" />
        <source>off</source>
        <translation>off</translation>
    </message>
    <message>
        <location filename="../widgets/calibration_wizard.cpp" line="382" />
        <source>Estimate: from the sixth recorded pose</source>
        <translation>Estimate: from the sixth recorded pose</translation>
    </message>
    <message>
        <location filename="../widgets/calibration_wizard.cpp" line="395" />
        <source>Not started: %1</source>
        <translation>Not started: %1</translation>
    </message>
    <message>
        <location filename="../widgets/calibration_wizard.cpp" line="399" />
        <source>Waiting for the first confirmation</source>
        <translation>Waiting for the first confirmation</translation>
    </message>
    <message>
        <location filename="../widgets/calibration_wizard.cpp" line="416" />
        <source>awaiting confirmation</source>
        <translation>awaiting confirmation</translation>
    </message>
    <message>
        <location filename="../widgets/calibration_wizard.cpp" line="417" />
        <source>Pose %1 of %2 (brush %3): confirm the move (the target is shown in blue in the 3D view)</source>
        <translation>Pose %1 of %2 (brush %3): confirm the move (the target is shown in blue in the 3D view)</translation>
    </message>
    <message>
        <location filename="../widgets/calibration_wizard.cpp" line="422" />
        <source>Move the arm to calibration pose %1 of %2 (brush %3)? The target is shown in blue in the 3D view; the arm moves with compliance off. Keep clear of it.</source>
        <translation>Move the arm to calibration pose %1 of %2 (brush %3)? The target is shown in blue in the 3D view; the arm moves with compliance off. Keep clear of it.</translation>
    </message>
    <message>
        <location filename="../widgets/calibration_wizard.cpp" line="427" />
        <source>Calibration: move the arm?</source>
        <translation>Calibration: move the arm?</translation>
    </message>
    <message>
        <location filename="../widgets/calibration_wizard.cpp" line="430" />
        <source>not confirmed</source>
        <translation>not confirmed</translation>
    </message>
    <message>
        <location filename="../widgets/calibration_wizard.cpp" line="437" />
        <source>moving</source>
        <translation>moving</translation>
    </message>
    <message>
        <location filename="../widgets/calibration_wizard.cpp" line="438" />
        <source>settling</source>
        <translation>settling</translation>
    </message>
    <message>
        <location filename="../widgets/calibration_wizard.cpp" line="439" />
        <source>recording</source>
        <translation>recording</translation>
    </message>
    <message>
        <location filename="../widgets/calibration_wizard.cpp" line="440" />
        <source>disturbed: repeating</source>
        <translation>disturbed: repeating</translation>
    </message>
    <message>
        <location filename="../widgets/calibration_wizard.cpp" line="441" />
        <source>brush spinning up</source>
        <translation>brush spinning up</translation>
    </message>
    <message>
        <location filename="../widgets/calibration_wizard.cpp" line="456" />
        <source>Pose %1 of %2 (brush %3): %4</source>
        <translation>Pose %1 of %2 (brush %3): %4</translation>
    </message>
    <message>
        <location filename="../widgets/calibration_wizard.cpp" line="464" />
        <source>recorded</source>
        <translation>recorded</translation>
    </message>
    <message>
        <location filename="../widgets/calibration_wizard.cpp" line="475" />
        <source>Estimate (brush %1, %2 poses): mass %3 kg, centre of mass %4 mm, offset f %5 N, m %6 N·m; condition number %7</source>
        <translation>Estimate (brush %1, %2 poses): mass %3 kg, centre of mass %4 mm, offset f %5 N, m %6 N·m; condition number %7</translation>
    </message>
    <message>
        <location filename="../widgets/calibration_wizard.cpp" line="485" />
        <source>Estimate: from the sixth recorded pose (%1 recorded)</source>
        <translation>Estimate: from the sixth recorded pose (%1 recorded)</translation>
    </message>
    <message>
        <location filename="../widgets/calibration_wizard.cpp" line="506" />
        <source>Completed: %1 recordings, %2 repeated after a disturbance. Next: the result.</source>
        <translation>Completed: %1 recordings, %2 repeated after a disturbance. Next: the result.</translation>
    </message>
    <message>
        <location filename="../widgets/calibration_wizard.cpp" line="521" />
        <source>Not completed: %1. The robot holds where it is; acknowledge the stop to continue.</source>
        <translation>Not completed: %1. The robot holds where it is; acknowledge the stop to continue.</translation>
    </message>
    <message>
        <location filename="../widgets/calibration_wizard.cpp" line="535" />
        <source>%1 poses, condition number %2 (refused above %3), largest residual %4 N, %5 recordings repeated; baseline %6.</source>
        <translation>%1 poses, condition number %2 (refused above %3), largest residual %4 N, %5 recordings repeated; baseline %6.</translation>
    </message>
    <message>
        <location filename="../widgets/calibration_wizard.cpp" line="542" />
        <source>subtracted</source>
        <translation>subtracted</translation>
    </message>
    <message>
        <location filename="../widgets/calibration_wizard.cpp" line="542" />
        <source>none (the arm's model error is in the result)</source>
        <translation>none (the arm's model error is in the result)</translation>
    </message>
    <message>
        <location filename="../widgets/calibration_wizard.cpp" line="552" />
        <source>total mass [kg]</source>
        <translation>total mass [kg]</translation>
    </message>
    <message>
        <location filename="../widgets/calibration_wizard.cpp" line="553" />
        <location filename="../widgets/calibration_wizard.cpp" line="564" />
        <source>kg</source>
        <translation>kg</translation>
    </message>
    <message>
        <location filename="../widgets/calibration_wizard.cpp" line="554" />
        <source>centre of mass [mm]</source>
        <translation>centre of mass [mm]</translation>
    </message>
    <message>
        <location filename="../widgets/calibration_wizard.cpp" line="555" />
        <location filename="../widgets/calibration_wizard.cpp" line="567" />
        <source>mm</source>
        <translation>mm</translation>
    </message>
    <message>
        <location filename="../widgets/calibration_wizard.cpp" line="563" />
        <source>%1: mass [kg]</source>
        <translation>%1: mass [kg]</translation>
    </message>
    <message>
        <location filename="../widgets/calibration_wizard.cpp" line="565" />
        <source>%1: centre of mass [mm]</source>
        <translation>%1: centre of mass [mm]</translation>
    </message>
    <message>
        <location filename="../widgets/calibration_wizard.cpp" line="569" />
        <source>wrench offset, force [N]</source>
        <translation>wrench offset, force [N]</translation>
    </message>
    <message>
        <location filename="../widgets/calibration_wizard.cpp" line="571" />
        <location filename="../widgets/calibration_wizard.cpp" line="581" />
        <source>N</source>
        <translation>N</translation>
    </message>
    <message>
        <location filename="../widgets/calibration_wizard.cpp" line="572" />
        <source>wrench offset, moment [N·m]</source>
        <translation>wrench offset, moment [N·m]</translation>
    </message>
    <message>
        <location filename="../widgets/calibration_wizard.cpp" line="575" />
        <source>N·m</source>
        <translation>N·m</translation>
    </message>
    <message>
        <location filename="../widgets/calibration_wizard.cpp" line="576" />
        <source>brush-on offset, force [N]</source>
        <translation>brush-on offset, force [N]</translation>
    </message>
    <message>
        <location filename="../widgets/calibration_wizard.cpp" line="577" />
        <source>not measured (kept)</source>
        <translation>not measured (kept)</translation>
    </message>
    <message>
        <location filename="../widgets/calibration_wizard.cpp" line="593" />
        <source>Changed by %1 (it matters from %2 %3): check the tool before applying it</source>
        <translation>Changed by %1 (it matters from %2 %3): check the tool before applying it</translation>
    </message>
    <message>
        <location filename="../widgets/calibration_wizard.cpp" line="595" />
        <source>%1 by %2</source>
        <translation>%1 by %2</translation>
    </message>
    <message>
        <location filename="../widgets/calibration_wizard.cpp" line="602" />
        <source>No difference that matters against the current tool file (mass within %1 kg, centre of mass within %2 mm, offsets within %3 N and %4 N·m).</source>
        <translation>No difference that matters against the current tool file (mass within %1 kg, centre of mass within %2 mm, offsets within %3 N and %4 N·m).</translation>
    </message>
    <message>
        <location filename="../widgets/calibration_wizard.cpp" line="606" />
        <source>Differences that matter (highlighted): %1. Check the tool's mounting before applying it.</source>
        <translation>Differences that matter (highlighted): %1. Check the tool's mounting before applying it.</translation>
    </message>
    <message>
        <location filename="../widgets/calibration_wizard.cpp" line="635" />
        <location filename="../widgets/calibration_wizard.cpp" line="674" />
        <source>no calibrated tool</source>
        <translation>no calibrated tool</translation>
    </message>
    <message>
        <location filename="../widgets/calibration_wizard.cpp" line="642" />
        <source>%1: cannot be written</source>
        <translation>%1: cannot be written</translation>
    </message>
    <message>
        <location filename="../widgets/calibration_wizard.cpp" line="653" />
        <source>%1 saved, but the report %2 cannot be written</source>
        <translation>%1 saved, but the report %2 cannot be written</translation>
    </message>
    <message>
        <location filename="../widgets/calibration_wizard.cpp" line="657" />
        <source>Saved the tool file to %1 and the report to %2</source>
        <translation>Saved the tool file to %1 and the report to %2</translation>
    </message>
    <message>
        <location filename="../widgets/calibration_wizard.cpp" line="665" />
        <source>Save the tool file</source>
        <translation>Save the tool file</translation>
    </message>
    <message>
        <location filename="../widgets/calibration_wizard.cpp" line="666" />
        <source>Tool files (*.yaml)</source>
        <translation>Tool files (*.yaml)</translation>
    </message>
    <message>
        <location filename="../widgets/calibration_wizard.cpp" line="678" />
        <source>Applied: the controller compensates the calibrated tool (%1 kg) from its next cycle</source>
        <translation>Applied: the controller compensates the calibrated tool (%1 kg) from its next cycle</translation>
    </message>
    <message>
        <location filename="../widgets/calibration_wizard.cpp" line="686" />
        <source>Apply the calibrated tool?</source>
        <translation>Apply the calibrated tool?</translation>
    </message>
    <message>
        <location filename="../widgets/calibration_wizard.cpp" line="687" />
        <source>Apply the calibrated tool (%1 kg) to the controller? The compensated force changes at once; with compliance on the arm may move by the difference.</source>
        <translation>Apply the calibrated tool (%1 kg) to the controller? The compensated force changes at once; with compliance on the arm may move by the difference.</translation>
    </message>
    <message>
        <location filename="../widgets/calibration_wizard.cpp" line="692" />
        <source>Not applied: %1</source>
        <translation>Not applied: %1</translation>
    </message>
</context>
<context>
    <name>capek::console::CheckDialog</name>
    <message>
        <location filename="../widgets/check_dialog.cpp" line="97" />
        <source>Folder for the check reports</source>
        <translation>Folder for the check reports</translation>
    </message>
    <message>
        <location filename="../widgets/check_dialog.cpp" line="124" />
        <source>Choose a folder for the report.</source>
        <translation>Choose a folder for the report.</translation>
    </message>
    <message>
        <location filename="../widgets/check_dialog.cpp" line="127" />
        <source>Not started: %1</source>
        <translation>Not started: %1</translation>
    </message>
    <message>
        <location filename="../widgets/check_dialog.cpp" line="136" />
        <source>Checking… the robot is answered with its own position; nothing moves.</source>
        <translation>Checking… the robot is answered with its own position; nothing moves.</translation>
    </message>
    <message>
        <location filename="../widgets/check_dialog.cpp" line="156" />
        <source>Check connection</source>
        <translation>Check connection</translation>
    </message>
    <message>
        <location filename="../widgets/check_dialog.cpp" line="157" />
        <source>A monitor-only session before anything moves: the console answers the robot with its own position and never commands motion, then judges the period, the connection's quality and latency, the robot's state and modes, the joints' margins, the payload against the tool file, the e-stops and I/O, and the controller's clock.</source>
        <translation>A monitor-only session before anything moves: the console answers the robot with its own position and never commands motion, then judges the period, the connection's quality and latency, the robot's state and modes, the joints' margins, the payload against the tool file, the e-stops and I/O, and the controller's clock.</translation>
    </message>
    <message>
        <location filename="../widgets/check_dialog.cpp" line="161" />
        <source>Duration</source>
        <translation>Duration</translation>
    </message>
    <message>
        <location filename="../widgets/check_dialog.cpp" line="162" />
        <source>Report folder</source>
        <translation>Report folder</translation>
    </message>
    <message>
        <location filename="../widgets/check_dialog.cpp" line="163" />
        <source>Choose…</source>
        <translation>Choose…</translation>
    </message>
    <message>
        <location filename="../widgets/check_dialog.cpp" line="164" />
        <source>Start check</source>
        <translation>Start check</translation>
    </message>
    <message>
        <location filename="../widgets/check_dialog.cpp" line="165" />
        <source>Close</source>
        <translation>Close</translation>
    </message>
    <message>
        <location filename="../widgets/check_dialog.cpp" line="166" />
        <source>Finding</source>
        <translation>Finding</translation>
    </message>
    <message>
        <location filename="../widgets/check_dialog.cpp" line="166" />
        <source>Verdict</source>
        <translation>Verdict</translation>
    </message>
    <message>
        <location filename="../widgets/check_dialog.cpp" line="166" />
        <source>Figure</source>
        <translation>Figure</translation>
    </message>
    <message>
        <location filename="../widgets/check_dialog.cpp" line="178" />
        <source>The check runs over FRI only: start the console with --robot HOST[:PORT].</source>
        <translation>The check runs over FRI only: start the console with --robot HOST[:PORT].</translation>
    </message>
    <message>
        <location filename="../widgets/check_dialog.cpp" line="180" />
        <source>Waiting for the robot's FRI session…</source>
        <translation>Waiting for the robot's FRI session…</translation>
    </message>
    <message>
        <location filename="../widgets/check_dialog.cpp" line="184" />
        <source>Connection</source>
        <translation>Connection</translation>
    </message>
    <message>
        <location filename="../widgets/check_dialog.cpp" line="185" />
        <source>Period and receive multiplier</source>
        <translation>Period and receive multiplier</translation>
    </message>
    <message>
        <location filename="../widgets/check_dialog.cpp" line="186" />
        <source>Connection quality</source>
        <translation>Connection quality</translation>
    </message>
    <message>
        <location filename="../widgets/check_dialog.cpp" line="187" />
        <source>Reply latency and missed periods</source>
        <translation>Reply latency and missed periods</translation>
    </message>
    <message>
        <location filename="../widgets/check_dialog.cpp" line="188" />
        <source>Session and motion</source>
        <translation>Session and motion</translation>
    </message>
    <message>
        <location filename="../widgets/check_dialog.cpp" line="189" />
        <source>Safety state</source>
        <translation>Safety state</translation>
    </message>
    <message>
        <location filename="../widgets/check_dialog.cpp" line="190" />
        <source>Operation mode</source>
        <translation>Operation mode</translation>
    </message>
    <message>
        <location filename="../widgets/check_dialog.cpp" line="191" />
        <source>Drives</source>
        <translation>Drives</translation>
    </message>
    <message>
        <location filename="../widgets/check_dialog.cpp" line="192" />
        <source>Control mode</source>
        <translation>Control mode</translation>
    </message>
    <message>
        <location filename="../widgets/check_dialog.cpp" line="193" />
        <source>Joints and limit margins</source>
        <translation>Joints and limit margins</translation>
    </message>
    <message>
        <location filename="../widgets/check_dialog.cpp" line="194" />
        <source>Payload (τ_ext at rest against the tool file)</source>
        <translation>Payload (τ_ext at rest against the tool file)</translation>
    </message>
    <message>
        <location filename="../widgets/check_dialog.cpp" line="195" />
        <source>E-stop circuits</source>
        <translation>E-stop circuits</translation>
    </message>
    <message>
        <location filename="../widgets/check_dialog.cpp" line="196" />
        <source>I/O box signals</source>
        <translation>I/O box signals</translation>
    </message>
    <message>
        <location filename="../widgets/check_dialog.cpp" line="197" />
        <source>Clock and timestamp regularity</source>
        <translation>Clock and timestamp regularity</translation>
    </message>
    <message>
        <location filename="../widgets/check_dialog.cpp" line="207" />
        <source>ACTIVE</source>
        <translation>ACTIVE</translation>
    </message>
    <message>
        <location filename="../widgets/check_dialog.cpp" line="207" />
        <source>released</source>
        <translation>released</translation>
    </message>
    <message>
        <location filename="../widgets/check_dialog.cpp" line="208" />
        <source>smartPAD %1, external A %2, external B %3, partner %4</source>
        <translation>smartPAD %1, external A %2, external B %3, partner %4</translation>
    </message>
    <message>
        <location filename="../widgets/check_dialog.cpp" line="215" />
        <source>%1 of %2 terminals set (%3); brush output %4</source>
        <translation>%1 of %2 terminals set (%3); brush output %4</translation>
    </message>
    <message>
        <location filename="../widgets/check_dialog.cpp" line="218" />
        <source>none</source>
        <translation>none</translation>
    </message>
    <message>
        <location filename="../widgets/check_dialog.cpp" line="219" />
        <source>ON</source>
        <translation>ON</translation>
    </message>
    <message>
        <location filename="../widgets/check_dialog.cpp" line="219" />
        <source>off</source>
        <translation>off</translation>
    </message>
    <message>
        <location filename="../widgets/check_dialog.cpp" line="221" />
        <source>no monitoring message</source>
        <translation>no monitoring message</translation>
    </message>
    <message>
        <location filename="../widgets/check_dialog.cpp" line="222" />
        <source>sendPeriod not reported</source>
        <translation>sendPeriod not reported</translation>
    </message>
    <message>
        <location filename="../widgets/check_dialog.cpp" line="223" />
        <source>τ_ext not reported</source>
        <translation>τ_ext not reported</translation>
    </message>
    <message>
        <location filename="../widgets/check_dialog.cpp" line="224" />
        <source>no timestamps</source>
        <translation>no timestamps</translation>
    </message>
    <message>
        <location filename="../widgets/check_dialog.cpp" line="236" />
        <source>pass</source>
        <translation>pass</translation>
    </message>
    <message>
        <location filename="../widgets/check_dialog.cpp" line="237" />
        <source>warn</source>
        <translation>warn</translation>
    </message>
    <message>
        <location filename="../widgets/check_dialog.cpp" line="238" />
        <source>fail</source>
        <translation>fail</translation>
    </message>
    <message>
        <location filename="../widgets/check_dialog.cpp" line="256" />
        <source>PASS</source>
        <translation>PASS</translation>
    </message>
    <message>
        <location filename="../widgets/check_dialog.cpp" line="257" />
        <source>WARN</source>
        <translation>WARN</translation>
    </message>
    <message>
        <location filename="../widgets/check_dialog.cpp" line="258" />
        <source>FAIL</source>
        <translation>FAIL</translation>
    </message>
    <message>
        <location filename="../widgets/check_dialog.cpp" line="259" />
        <source>Result: %1. Report: %2</source>
        <translation>Result: %1. Report: %2</translation>
    </message>
    <message>
        <location filename="../widgets/check_dialog.cpp" line="260" />
        <source>Result: %1. The report could not be written: %2</source>
        <translation>Result: %1. The report could not be written: %2</translation>
    </message>
</context>
<context>
    <name>capek::console::CleanPanel</name>
    <message>
        <location filename="../widgets/clean_panel.cpp" line="73" />
        <source>N, last %1 s</source>
        <translation>N, last %1 s</translation>
    </message>
    <message>
        <location filename="../widgets/clean_panel.cpp" line="277" />
        <source>Open a shoe file</source>
        <translation>Open a shoe file</translation>
    </message>
    <message>
        <location filename="../widgets/clean_panel.cpp" line="278" />
        <source>Shoe files (*.yaml *.yml);;All files (*)</source>
        <translation>Shoe files (*.yaml *.yml);;All files (*)</translation>
    </message>
    <message>
        <location filename="../widgets/clean_panel.cpp" line="322" />
        <source>Cannot use %1:
%2</source>
        <translation>Cannot use %1:
%2</translation>
    </message>
    <message>
        <location filename="../widgets/clean_panel.cpp" line="408" />
        <source>%1 strokes, %2 (estimated), on %3</source>
        <translation>%1 strokes, %2 (estimated), on %3</translation>
    </message>
    <message>
        <location filename="../widgets/clean_panel.cpp" line="412" />
        <source>Planned where the touches found the shoe.</source>
        <translation>Planned where the touches found the shoe.</translation>
    </message>
    <message>
        <location filename="../widgets/clean_panel.cpp" line="414" />
        <source>First %1 touches find where the shoe really is; the strokes are then planned there.</source>
        <translation>First %1 touches find where the shoe really is; the strokes are then planned there.</translation>
    </message>
    <message>
        <location filename="../widgets/clean_panel.cpp" line="417" />
        <source>The shoe is set down where it is shown in blue when the run starts.</source>
        <translation>The shoe is set down where it is shown in blue when the run starts.</translation>
    </message>
    <message>
        <location filename="../widgets/clean_panel.cpp" line="422" />
        <source>%1. %2 (%3, %4 s)</source>
        <translation>%1. %2 (%3, %4 s)</translation>
    </message>
    <message>
        <location filename="../widgets/clean_panel.cpp" line="447" />
        <source>Running…</source>
        <translation>Running…</translation>
    </message>
    <message>
        <location filename="../widgets/clean_panel.cpp" line="471" />
        <source>Resume the cleaning?</source>
        <translation>Resume the cleaning?</translation>
    </message>
    <message>
        <location filename="../widgets/clean_panel.cpp" line="471" />
        <source>Clean the shoe?</source>
        <translation>Clean the shoe?</translation>
    </message>
    <message>
        <location filename="../widgets/clean_panel.cpp" line="474" />
        <source>First target: %1</source>
        <translation>First target: %1</translation>
    </message>
    <message>
        <location filename="../widgets/clean_panel.cpp" line="490" />
        <source>Refused: %1</source>
        <translation>Refused: %1</translation>
    </message>
    <message>
        <location filename="../widgets/clean_panel.cpp" line="496" />
        <source>Completed: %1 of %2 strokes brushed.</source>
        <translation>Completed: %1 of %2 strokes brushed.</translation>
    </message>
    <message>
        <location filename="../widgets/clean_panel.cpp" line="498" />
        <source>Aborted in stroke %1 of %2: %3</source>
        <translation>Aborted in stroke %1 of %2: %3</translation>
    </message>
    <message>
        <location filename="../widgets/clean_panel.cpp" line="500" />
        <source>Not completed (stroke %1 of %2): %3</source>
        <translation>Not completed (stroke %1 of %2): %3</translation>
    </message>
    <message>
        <location filename="../widgets/clean_panel.cpp" line="501" />
        <source>Resumed after a stop: %1×</source>
        <translation>Resumed after a stop: %1×</translation>
    </message>
    <message>
        <location filename="../widgets/clean_panel.cpp" line="503" />
        <source>Shoe found %1, %2, %3 mm and %4° from where expected (fit %5 mm RMS); the strokes planned there.</source>
        <translation>Shoe found %1, %2, %3 mm and %4° from where expected (fit %5 mm RMS); the strokes planned there.</translation>
    </message>
    <message>
        <location filename="../widgets/clean_panel.cpp" line="506" />
        <source>Normal-force RMS error: %1 N (target ≤ 1 N)</source>
        <translation>Normal-force RMS error: %1 N (target ≤ 1 N)</translation>
    </message>
    <message>
        <location filename="../widgets/clean_panel.cpp" line="507" />
        <source>Largest contact force: %1 N</source>
        <translation>Largest contact force: %1 N</translation>
    </message>
    <message>
        <location filename="../widgets/clean_panel.cpp" line="508" />
        <source>Upper brushed: %1 % (target ≥ 95 %)</source>
        <translation>Upper brushed: %1 % (target ≥ 95 %)</translation>
    </message>
    <message>
        <location filename="../widgets/clean_panel.cpp" line="509" />
        <source>Duration: %1 s (estimated %2 s)</source>
        <translation>Duration: %1 s (estimated %2 s)</translation>
    </message>
    <message>
        <location filename="../widgets/clean_panel.cpp" line="510" />
        <source>Forces from the physics (the simulated contact force).</source>
        <translation>Forces from the physics (the simulated contact force).</translation>
    </message>
    <message>
        <location filename="../widgets/clean_panel.cpp" line="511" />
        <source>Forces from the controller's estimate (its wrench along the planned normal).</source>
        <translation>Forces from the controller's estimate (its wrench along the planned normal).</translation>
    </message>
    <message>
        <location filename="../widgets/clean_panel.cpp" line="512" />
        <source>Files in %1: %2</source>
        <translation>Files in %1: %2</translation>
    </message>
    <message>
        <location filename="../widgets/clean_panel.cpp" line="513" />
        <source>Figures: %1</source>
        <translation>Figures: %1</translation>
    </message>
    <message>
        <location filename="../widgets/clean_panel.cpp" line="548" />
        <location filename="../widgets/clean_panel.cpp" line="549" />
        <source>Shoe</source>
        <translation>Shoe</translation>
    </message>
    <message>
        <location filename="../widgets/clean_panel.cpp" line="552" />
        <source>built-in (%1)</source>
        <translation>built-in (%1)</translation>
    </message>
    <message>
        <location filename="../widgets/clean_panel.cpp" line="553" />
        <source>%1 (%2)</source>
        <translation>%1 (%2)</translation>
    </message>
    <message>
        <location filename="../widgets/clean_panel.cpp" line="555" />
        <source>Built-in</source>
        <translation>Built-in</translation>
    </message>
    <message>
        <location filename="../widgets/clean_panel.cpp" line="556" />
        <source>Open…</source>
        <translation>Open…</translation>
    </message>
    <message>
        <location filename="../widgets/clean_panel.cpp" line="557" />
        <source>Brushing</source>
        <translation>Brushing</translation>
    </message>
    <message>
        <location filename="../widgets/clean_panel.cpp" line="558" />
        <source>Force [N]</source>
        <translation>Force [N]</translation>
    </message>
    <message>
        <location filename="../widgets/clean_panel.cpp" line="559" />
        <source>Limit [N]</source>
        <translation>Limit [N]</translation>
    </message>
    <message>
        <location filename="../widgets/clean_panel.cpp" line="560" />
        <source>Speed [mm/s]</source>
        <translation>Speed [mm/s]</translation>
    </message>
    <message>
        <location filename="../widgets/clean_panel.cpp" line="561" />
        <source>Spacing [mm]</source>
        <translation>Spacing [mm]</translation>
    </message>
    <message>
        <location filename="../widgets/clean_panel.cpp" line="562" />
        <source>The normal force the brush presses with, 1–30 N</source>
        <translation>The normal force the brush presses with, 1–30 N</translation>
    </message>
    <message>
        <location filename="../widgets/clean_panel.cpp" line="563" />
        <source>Above this force the arm stops (latched)</source>
        <translation>Above this force the arm stops (latched)</translation>
    </message>
    <message>
        <location filename="../widgets/clean_panel.cpp" line="564" />
        <source>The roller's speed along a stroke</source>
        <translation>The roller's speed along a stroke</translation>
    </message>
    <message>
        <location filename="../widgets/clean_panel.cpp" line="565" />
        <source>The distance between neighbouring strokes</source>
        <translation>The distance between neighbouring strokes</translation>
    </message>
    <message>
        <location filename="../widgets/clean_panel.cpp" line="566" />
        <source>Shoe shift (simulated cell)</source>
        <translation>Shoe shift (simulated cell)</translation>
    </message>
    <message>
        <location filename="../widgets/clean_panel.cpp" line="567" />
        <source>dx [mm]</source>
        <translation>dx [mm]</translation>
    </message>
    <message>
        <location filename="../widgets/clean_panel.cpp" line="568" />
        <source>dy [mm]</source>
        <translation>dy [mm]</translation>
    </message>
    <message>
        <location filename="../widgets/clean_panel.cpp" line="569" />
        <source>dz [mm]</source>
        <translation>dz [mm]</translation>
    </message>
    <message>
        <location filename="../widgets/clean_panel.cpp" line="570" />
        <source>yaw [°]</source>
        <translation>yaw [°]</translation>
    </message>
    <message>
        <location filename="../widgets/clean_panel.cpp" line="574" />
        <source>Only with the embedded simulated cell: on the robot the shoe is where it stands.</source>
        <translation>Only with the embedded simulated cell: on the robot the shoe is where it stands.</translation>
    </message>
    <message>
        <location filename="../widgets/clean_panel.cpp" line="575" />
        <source>Clean the shoe</source>
        <translation>Clean the shoe</translation>
    </message>
    <message>
        <location filename="../widgets/clean_panel.cpp" line="576" />
        <source>Output folder</source>
        <translation>Output folder</translation>
    </message>
    <message>
        <location filename="../widgets/clean_panel.cpp" line="577" />
        <source>Preview</source>
        <translation>Preview</translation>
    </message>
    <message>
        <location filename="../widgets/clean_panel.cpp" line="578" />
        <source>Plan the strokes and show them in the 3D view; nothing moves</source>
        <translation>Plan the strokes and show them in the 3D view; nothing moves</translation>
    </message>
    <message>
        <location filename="../widgets/clean_panel.cpp" line="579" />
        <source>The built-in test shoe</source>
        <translation>The built-in test shoe</translation>
    </message>
    <message>
        <location filename="../widgets/clean_panel.cpp" line="580" />
        <source>A shoe description (YAML) or a scanned mesh</source>
        <translation>A shoe description (YAML) or a scanned mesh</translation>
    </message>
    <message>
        <location filename="../widgets/clean_panel.cpp" line="581" />
        <source>Each cleaning writes a new subfolder here</source>
        <translation>Each cleaning writes a new subfolder here</translation>
    </message>
    <message>
        <location filename="../widgets/clean_panel.cpp" line="582" />
        <source>Ends the cleaning; the arm holds where it is</source>
        <translation>Ends the cleaning; the arm holds where it is</translation>
    </message>
    <message>
        <location filename="../widgets/clean_panel.cpp" line="584" />
        <source>Moves the simulated shoe away from where the plan expects it</source>
        <translation>Moves the simulated shoe away from where the plan expects it</translation>
    </message>
    <message>
        <location filename="../widgets/clean_panel.cpp" line="585" />
        <source>Run…</source>
        <translation>Run…</translation>
    </message>
    <message>
        <location filename="../widgets/clean_panel.cpp" line="586" />
        <source>Abort</source>
        <translation>Abort</translation>
    </message>
    <message>
        <location filename="../widgets/clean_panel.cpp" line="587" />
        <source>Overall</source>
        <translation>Overall</translation>
    </message>
    <message>
        <location filename="../widgets/clean_panel.cpp" line="589" />
        <source>The plan cannot be made: %1</source>
        <translation>The plan cannot be made: %1</translation>
    </message>
    <message>
        <location filename="../widgets/clean_panel.cpp" line="593" />
        <source>Preview plans the strokes (nothing moves).</source>
        <translation>Preview plans the strokes (nothing moves).</translation>
    </message>
    <message>
        <location filename="../widgets/clean_panel.cpp" line="608" />
        <source>Acknowledge the stop first</source>
        <translation>Acknowledge the stop first</translation>
    </message>
    <message>
        <location filename="../widgets/clean_panel.cpp" line="608" />
        <source>Brushes the shoe (asks first)</source>
        <translation>Brushes the shoe (asks first)</translation>
    </message>
    <message>
        <location filename="../widgets/clean_panel.cpp" line="622" />
        <source>Finding the shoe: touch %1 of %2 (the brush still)</source>
        <translation>Finding the shoe: touch %1 of %2 (the brush still)</translation>
    </message>
    <message>
        <location filename="../widgets/clean_panel.cpp" line="626" />
        <source>Waiting for confirmation</source>
        <translation>Waiting for confirmation</translation>
    </message>
    <message>
        <location filename="../widgets/clean_panel.cpp" line="631" />
        <source>Stroke %1 of %2: %3</source>
        <translation>Stroke %1 of %2: %3</translation>
    </message>
    <message>
        <location filename="../widgets/clean_panel.cpp" line="623" />
        <location filename="../widgets/clean_panel.cpp" line="632" />
        <source>Stopped: acknowledge to be asked whether to resume from it</source>
        <translation>Stopped: acknowledge to be asked whether to resume from it</translation>
    </message>
    <message>
        <location filename="../widgets/clean_panel.cpp" line="572" />
        <source>Where the shoe really stands against where the plan expects it: the plan does not know the shift; the touches find the shoe and the force its surface.</source>
        <translation>Where the shoe really stands against where the plan expects it: the plan does not know the shift; the touches find the shoe and the force its surface.</translation>
    </message>
    <message>
        <location filename="../widgets/clean_panel.cpp" line="636" />
        <location filename="../widgets/clean_panel.cpp" line="638" />
        <source>%1 %</source>
        <translation>%1 %</translation>
    </message>
    <message>
        <location filename="../widgets/clean_panel.cpp" line="640" />
        <source>Normal force: %1 N (reference %2 N; %3)</source>
        <translation>Normal force: %1 N (reference %2 N; %3)</translation>
    </message>
    <message>
        <location filename="../widgets/clean_panel.cpp" line="643" />
        <source>the simulated contact force</source>
        <translation>the simulated contact force</translation>
    </message>
    <message>
        <location filename="../widgets/clean_panel.cpp" line="643" />
        <source>the controller's estimate</source>
        <translation>the controller's estimate</translation>
    </message>
    <message>
        <location filename="../widgets/clean_panel.cpp" line="652" />
        <source>Coverage: %1 % of the upper (%2 of %3 cells brushed; green in the 3D view)</source>
        <translation>Coverage: %1 % of the upper (%2 of %3 cells brushed; green in the 3D view)</translation>
    </message>
</context>
<context>
    <name>capek::console::Confirmation</name>
    <message>
        <location filename="../widgets/confirmation.cpp" line="52" />
        <source>&amp;Yes</source>
        <translation>&amp;Yes</translation>
    </message>
    <message>
        <location filename="../widgets/confirmation.cpp" line="53" />
        <source>&amp;No</source>
        <translation>&amp;No</translation>
    </message>
</context>
<context>
    <name>capek::console::ControllerFacade</name>
    <message>
        <location filename="../widgets/controller_facade.cpp" line="68" />
        <source>unknown pose '%1'</source>
        <translation>unknown pose '%1'</translation>
    </message>
    <message>
        <location filename="../widgets/controller_facade.cpp" line="73" />
        <source>no built-in tool for the cell's mount</source>
        <translation>no built-in tool for the cell's mount</translation>
    </message>
    <message>
        <location filename="../widgets/controller_facade.cpp" line="162" />
        <source>period_s: must be the link's period, %1 s</source>
        <translation>period_s: must be the link's period, %1 s</translation>
    </message>
    <message>
        <location filename="../widgets/controller_facade.cpp" line="167" />
        <source>an experiment, a calibration or a cleaning is running: apply the settings after it</source>
        <translation>an experiment, a calibration or a cleaning is running: apply the settings after it</translation>
    </message>
    <message>
        <location filename="../widgets/controller_facade.cpp" line="233" />
        <source>no session with the robot: waiting for it</source>
        <translation>no session with the robot: waiting for it</translation>
    </message>
    <message>
        <location filename="../widgets/controller_facade.cpp" line="234" />
        <source>the robot's session is refused: %1</source>
        <translation>the robot's session is refused: %1</translation>
    </message>
    <message>
        <location filename="../widgets/controller_facade.cpp" line="250" />
        <location filename="../widgets/controller_facade.cpp" line="259" />
        <location filename="../widgets/controller_facade_cleaning.cpp" line="67" />
        <source>the robot is stopped: acknowledge the stop first</source>
        <translation>the robot is stopped: acknowledge the stop first</translation>
    </message>
    <message>
        <location filename="../widgets/controller_facade.cpp" line="263" />
        <source>an experiment is running</source>
        <translation>an experiment is running</translation>
    </message>
    <message>
        <location filename="../widgets/controller_facade.cpp" line="267" />
        <source>a calibration is running</source>
        <translation>a calibration is running</translation>
    </message>
    <message>
        <location filename="../widgets/controller_facade.cpp" line="271" />
        <source>a cleaning is running</source>
        <translation>a cleaning is running</translation>
    </message>
    <message>
        <location filename="../widgets/controller_facade.cpp" line="275" />
        <source>the connection check is running</source>
        <translation>the connection check is running</translation>
    </message>
    <message>
        <location filename="../widgets/controller_facade.cpp" line="279" />
        <source>the target is outside the joint limits</source>
        <translation>the target is outside the joint limits</translation>
    </message>
    <message>
        <location filename="../widgets/controller_facade.cpp" line="510" />
        <source>the connection check runs over FRI only (start the console with --robot)</source>
        <translation>the connection check runs over FRI only (start the console with --robot)</translation>
    </message>
    <message>
        <location filename="../widgets/controller_facade.cpp" line="511" />
        <source>an experiment, a calibration, a cleaning or a check is running</source>
        <translation>an experiment, a calibration, a cleaning or a check is running</translation>
    </message>
    <message>
        <location filename="../widgets/controller_facade.cpp" line="514" />
        <source>the robot is moving: start the check once it holds</source>
        <translation>the robot is moving: start the check once it holds</translation>
    </message>
    <message>
        <location filename="../widgets/controller_facade.cpp" line="515" />
        <source>the duration must be 0.5–3600 s</source>
        <translation>the duration must be 0.5–3600 s</translation>
    </message>
    <message>
        <location filename="../widgets/controller_facade.cpp" line="516" />
        <source>no folder for the report</source>
        <translation>no folder for the report</translation>
    </message>
    <message>
        <location filename="../widgets/controller_facade.cpp" line="517" />
        <source>cannot make the folder %1</source>
        <translation>cannot make the folder %1</translation>
    </message>
    <message>
        <location filename="../widgets/controller_facade_activities.cpp" line="19" />
        <location filename="../widgets/controller_facade_activities.cpp" line="156" />
        <location filename="../widgets/controller_facade_cleaning.cpp" line="66" />
        <source>an experiment, a calibration or a cleaning is already running</source>
        <translation>an experiment, a calibration or a cleaning is already running</translation>
    </message>
    <message>
        <location filename="../widgets/controller_facade_activities.cpp" line="24" />
        <source>unknown experiment '%1'</source>
        <translation>unknown experiment '%1'</translation>
    </message>
    <message>
        <location filename="../widgets/controller_facade_activities.cpp" line="128" />
        <source>an experiment, a calibration or a cleaning is running</source>
        <translation>an experiment, a calibration or a cleaning is running</translation>
    </message>
    <message>
        <location filename="../widgets/result_text.cpp" line="16" />
        <source>Refused: %1</source>
        <translation>Refused: %1</translation>
    </message>
    <message>
        <location filename="../widgets/result_text.cpp" line="18" />
        <source>Completed.</source>
        <translation>Completed.</translation>
    </message>
    <message>
        <location filename="../widgets/result_text.cpp" line="19" />
        <source>Aborted: %1</source>
        <translation>Aborted: %1</translation>
    </message>
    <message>
        <location filename="../widgets/result_text.cpp" line="22" />
        <source>%1 samples, %2 drops</source>
        <translation>%1 samples, %2 drops</translation>
    </message>
    <message>
        <location filename="../widgets/controller_facade_cleaning.cpp" line="44" />
        <source>the shoe has no surface to brush</source>
        <translation>the shoe has no surface to brush</translation>
    </message>
    <message>
        <location filename="../widgets/controller_facade_cleaning.cpp" line="61" />
        <source>the shoe's shift is the simulated cell's: on the robot the shoe is where it stands</source>
        <translation>the shoe's shift is the simulated cell's: on the robot the shoe is where it stands</translation>
    </message>
    <message>
        <location filename="../widgets/controller_facade_cleaning.cpp" line="63" />
        <source>%1 is a scanned mesh: the simulated cell builds shoes from primitives only; brush it on the robot</source>
        <translation>%1 is a scanned mesh: the simulated cell builds shoes from primitives only; brush it on the robot</translation>
    </message>
    <message>
        <location filename="../widgets/controller_facade_cleaning.cpp" line="76" />
        <source>the plan cannot be made: %1</source>
        <translation>the plan cannot be made: %1</translation>
    </message>
</context>
<context>
    <name>capek::console::ExperimentForm</name>
    <message>
        <location filename="../widgets/experiment_form.cpp" line="125" />
        <source>unknown experiment</source>
        <translation>unknown experiment</translation>
    </message>
</context>
<context>
    <name>capek::console::ExperimentsPanel</name>
    <message>
        <location filename="../widgets/experiments_panel.cpp" line="163" />
        <source>unknown pose %1</source>
        <translation>unknown pose %1</translation>
    </message>
    <message>
        <location filename="../widgets/experiments_panel.cpp" line="169" />
        <source>Move the robot</source>
        <translation>Move the robot</translation>
    </message>
    <message>
        <location filename="../widgets/experiments_panel.cpp" line="167" />
        <source>Move the arm to %1 now?</source>
        <translation>Move the arm to %1 now?</translation>
    </message>
    <message>
        <location filename="../widgets/experiments_panel.cpp" line="203" />
        <source>Running…</source>
        <translation>Running…</translation>
    </message>
    <message>
        <location filename="../widgets/experiments_panel.cpp" line="221" />
        <source>Motion</source>
        <translation>Motion</translation>
    </message>
    <message>
        <location filename="../widgets/experiments_panel.cpp" line="222" />
        <source>Pose</source>
        <translation>Pose</translation>
    </message>
    <message>
        <location filename="../widgets/experiments_panel.cpp" line="223" />
        <source>Move…</source>
        <translation>Move…</translation>
    </message>
    <message>
        <location filename="../widgets/experiments_panel.cpp" line="197" />
        <source>Run an experiment</source>
        <translation>Run an experiment</translation>
    </message>
    <message>
        <location filename="../widgets/experiments_panel.cpp" line="196" />
        <source>The brush motor runs during the experiment.</source>
        <translation>The brush motor runs during the experiment.</translation>
    </message>
    <message>
        <location filename="../widgets/experiments_panel.cpp" line="197" />
        <source>Start?</source>
        <translation>Start?</translation>
    </message>
    <message>
        <location filename="../widgets/experiments_panel.cpp" line="224" />
        <source>Calibrate tool…</source>
        <translation>Calibrate tool…</translation>
    </message>
    <message>
        <location filename="../widgets/experiments_panel.cpp" line="225" />
        <source>Experiments (thesis chapter 9)</source>
        <translation>Experiments (thesis chapter 9)</translation>
    </message>
    <message>
        <location filename="../widgets/experiments_panel.cpp" line="226" />
        <source>Experiment</source>
        <translation>Experiment</translation>
    </message>
    <message>
        <location filename="../widgets/experiments_panel.cpp" line="234" />
        <source>Output folder</source>
        <translation>Output folder</translation>
    </message>
    <message>
        <location filename="../widgets/experiments_panel.cpp" line="235" />
        <source>Run…</source>
        <translation>Run…</translation>
    </message>
    <message>
        <location filename="../widgets/experiments_panel.cpp" line="236" />
        <source>Abort</source>
        <translation>Abort</translation>
    </message>
    <message>
        <location filename="../widgets/experiments_panel.cpp" line="237" />
        <source>Open output folder</source>
        <translation>Open output folder</translation>
    </message>
    <message>
        <location filename="../widgets/experiments_panel.cpp" line="238" />
        <source>The named poses (resources/poses.yaml)</source>
        <translation>The named poses (resources/poses.yaml)</translation>
    </message>
    <message>
        <location filename="../widgets/experiments_panel.cpp" line="239" />
        <source>Measure the tool's mass and centre of mass (the arm moves, after confirmation)</source>
        <translation>Measure the tool's mass and centre of mass (the arm moves, after confirmation)</translation>
    </message>
    <message>
        <location filename="../widgets/experiments_panel.cpp" line="240" />
        <source>The procedures of the thesis's chapter 9</source>
        <translation>The procedures of the thesis's chapter 9</translation>
    </message>
    <message>
        <location filename="../widgets/experiments_panel.cpp" line="241" />
        <source>Each run writes a new subfolder here</source>
        <translation>Each run writes a new subfolder here</translation>
    </message>
    <message>
        <location filename="../widgets/experiments_panel.cpp" line="242" />
        <source>Shows the experiment's plan and asks before anything moves</source>
        <translation>Shows the experiment's plan and asks before anything moves</translation>
    </message>
    <message>
        <location filename="../widgets/experiments_panel.cpp" line="243" />
        <source>Ends the experiment; the arm holds where it is</source>
        <translation>Ends the experiment; the arm holds where it is</translation>
    </message>
    <message>
        <location filename="../widgets/experiments_panel.cpp" line="244" />
        <source>The last run's folder</source>
        <translation>The last run's folder</translation>
    </message>
    <message>
        <location filename="../widgets/experiments_panel.cpp" line="265" />
        <source>%1 %</source>
        <translation>%1 %</translation>
    </message>
    <message>
        <location filename="../widgets/experiments_panel.cpp" line="268" />
        <source>waiting for confirmation</source>
        <translation>waiting for confirmation</translation>
    </message>
    <message>
        <location filename="../widgets/experiments_panel.cpp" line="268" />
        <source>Phase: %1</source>
        <translation>Phase: %1</translation>
    </message>
    <message>
        <location filename="../widgets/experiments_panel.cpp" line="270" />
        <source>Fix the marked parameter first</source>
        <translation>Fix the marked parameter first</translation>
    </message>
    <message>
        <location filename="../widgets/experiments_panel.cpp" line="271" />
        <location filename="../widgets/experiments_panel.cpp" line="274" />
        <source>Acknowledge the stop first</source>
        <translation>Acknowledge the stop first</translation>
    </message>
    <message>
        <location filename="../widgets/experiments_panel.cpp" line="274" />
        <source>Moves the arm to the pose (asks first)</source>
        <translation>Moves the arm to the pose (asks first)</translation>
    </message>
</context>
<context>
    <name>capek::console::HelpMenu</name>
    <message>
        <location filename="../widgets/help_menu.cpp" line="47" />
        <source>About Capek Console</source>
        <translation>About Capek Console</translation>
    </message>
    <message>
        <location filename="../widgets/help_menu.cpp" line="48" />
        <source>Keyboard shortcuts</source>
        <translation>Keyboard shortcuts</translation>
    </message>
    <message>
        <location filename="../widgets/help_menu.cpp" line="49" />
        <source>Operator guide</source>
        <translation>Operator guide</translation>
    </message>
    <message>
        <location filename="../widgets/help_menu.cpp" line="50" />
        <source>3D view: mouse controls</source>
        <translation>3D view: mouse controls</translation>
    </message>
    <message>
        <location filename="../widgets/help_menu.cpp" line="59" />
        <source>&lt;p&gt;The operator console of the KUKA LBR iiwa 7 shoe-cleaning cell.&lt;/p&gt;</source>
        <translation>&lt;p&gt;The operator console of the KUKA LBR iiwa 7 shoe-cleaning cell.&lt;/p&gt;</translation>
    </message>
    <message>
        <location filename="../widgets/help_menu.cpp" line="60" />
        <source>Version</source>
        <translation>Version</translation>
    </message>
    <message>
        <location filename="../widgets/help_menu.cpp" line="61" />
        <source>Build</source>
        <translation>Build</translation>
    </message>
    <message>
        <location filename="../widgets/help_menu.cpp" line="61" />
        <source>%1, built %2 %3</source>
        <translation>%1, built %2 %3</translation>
    </message>
    <message>
        <location filename="../widgets/help_menu.cpp" line="63" />
        <source>Qt</source>
        <translation>Qt</translation>
    </message>
    <message>
        <location filename="../widgets/help_menu.cpp" line="63" />
        <source>%1 (built with %2)</source>
        <translation>%1 (built with %2)</translation>
    </message>
    <message>
        <location filename="../widgets/help_menu.cpp" line="64" />
        <source>Connection</source>
        <translation>Connection</translation>
    </message>
    <message>
        <location filename="../widgets/help_menu.cpp" line="67" />
        <source>Esc</source>
        <translation>Esc</translation>
    </message>
    <message>
        <location filename="../widgets/help_menu.cpp" line="67" />
        <source>Software stop, from any window of the console (not the hardware emergency stop)</source>
        <translation>Software stop, from any window of the console (not the hardware emergency stop)</translation>
    </message>
    <message>
        <location filename="../widgets/help_menu.cpp" line="68" />
        <source>F1</source>
        <translation>F1</translation>
    </message>
    <message>
        <location filename="../widgets/help_menu.cpp" line="68" />
        <source>This operator guide</source>
        <translation>This operator guide</translation>
    </message>
    <message>
        <location filename="../widgets/help_menu.cpp" line="69" />
        <source>Alt+F, Alt+V, Alt+L, Alt+S, Alt+H</source>
        <translation>Alt+F, Alt+V, Alt+L, Alt+S, Alt+H</translation>
    </message>
    <message>
        <location filename="../widgets/help_menu.cpp" line="69" />
        <source>The menus: File, View, Language, Settings, Help</source>
        <translation>The menus: File, View, Language, Settings, Help</translation>
    </message>
    <message>
        <location filename="../widgets/help_menu.cpp" line="70" />
        <source>Tab, Shift+Tab</source>
        <translation>Tab, Shift+Tab</translation>
    </message>
    <message>
        <location filename="../widgets/help_menu.cpp" line="70" />
        <source>The next or previous field or button</source>
        <translation>The next or previous field or button</translation>
    </message>
    <message>
        <location filename="../widgets/help_menu.cpp" line="71" />
        <source>Space</source>
        <translation>Space</translation>
    </message>
    <message>
        <location filename="../widgets/help_menu.cpp" line="71" />
        <source>Presses the focused button</source>
        <translation>Presses the focused button</translation>
    </message>
    <message>
        <location filename="../widgets/help_menu.cpp" line="72" />
        <source>Y, N (in a confirmation)</source>
        <translation>Y, N (in a confirmation)</translation>
    </message>
    <message>
        <location filename="../widgets/help_menu.cpp" line="72" />
        <source>Yes, No; Esc or Enter answers No (the default)</source>
        <translation>Yes, No; Esc or Enter answers No (the default)</translation>
    </message>
    <message>
        <location filename="../widgets/help_menu.cpp" line="75" />
        <source>&lt;h3&gt;Start&lt;/h3&gt;&lt;p&gt;The console starts on the embedded simulated cell, or on the robot with &lt;tt&gt;--robot HOST[:PORT]&lt;/tt&gt;. The banner at the top says whether the robot runs or is stopped. On the robot, run &lt;b&gt;Settings → Check connection…&lt;/b&gt; before the first move: nothing moves during the check. The stiffness editor offers the settings file used last; nothing is applied until you press Apply.&lt;/p&gt;</source>
        <translation>&lt;h3&gt;Start&lt;/h3&gt;&lt;p&gt;The console starts on the embedded simulated cell, or on the robot with &lt;tt&gt;--robot HOST[:PORT]&lt;/tt&gt;. The banner at the top says whether the robot runs or is stopped. On the robot, run &lt;b&gt;Settings → Check connection…&lt;/b&gt; before the first move: nothing moves during the check. The stiffness editor offers the settings file used last; nothing is applied until you press Apply.&lt;/p&gt;</translation>
    </message>
    <message>
        <location filename="../widgets/help_menu.cpp" line="80" />
        <source>&lt;h3&gt;Stop and acknowledge&lt;/h3&gt;&lt;p&gt;&lt;b&gt;SOFTWARE STOP (Esc)&lt;/b&gt; latches a stop: the arm holds. It is not the emergency stop: in danger use the smartPAD's or the cell's emergency stop. After any stop, release and reset the emergency stop, then press &lt;b&gt;Acknowledge&lt;/b&gt;. Nothing asked before the stop continues by itself.&lt;/p&gt;</source>
        <translation>&lt;h3&gt;Stop and acknowledge&lt;/h3&gt;&lt;p&gt;&lt;b&gt;SOFTWARE STOP (Esc)&lt;/b&gt; latches a stop: the arm holds. It is not the emergency stop: in danger use the smartPAD's or the cell's emergency stop. After any stop, release and reset the emergency stop, then press &lt;b&gt;Acknowledge&lt;/b&gt;. Nothing asked before the stop continues by itself.&lt;/p&gt;</translation>
    </message>
    <message>
        <location filename="../widgets/help_menu.cpp" line="84" />
        <source>&lt;h3&gt;Experiments&lt;/h3&gt;&lt;p&gt;In &lt;b&gt;Motion and experiments&lt;/b&gt; choose a pose or an experiment. Parameters are checked as you type (a red field is out of range). &lt;b&gt;Move…&lt;/b&gt; and &lt;b&gt;Run…&lt;/b&gt; ask first, naming the target pose, its joints and the duration, and show the target in blue in the 3D view. &lt;b&gt;Abort&lt;/b&gt; holds the arm; the results go to the output folder (report.md, summary.json, samples.csv).&lt;/p&gt;</source>
        <translation>&lt;h3&gt;Experiments&lt;/h3&gt;&lt;p&gt;In &lt;b&gt;Motion and experiments&lt;/b&gt; choose a pose or an experiment. Parameters are checked as you type (a red field is out of range). &lt;b&gt;Move…&lt;/b&gt; and &lt;b&gt;Run…&lt;/b&gt; ask first, naming the target pose, its joints and the duration, and show the target in blue in the 3D view. &lt;b&gt;Abort&lt;/b&gt; holds the arm; the results go to the output folder (report.md, summary.json, samples.csv).&lt;/p&gt;</translation>
    </message>
    <message>
        <location filename="../widgets/help_menu.cpp" line="89" />
        <source>&lt;h3&gt;Calibration&lt;/h3&gt;&lt;p&gt;&lt;b&gt;Calibrate tool…&lt;/b&gt; measures the tool's mass, centre of mass and offsets. The wizard moves the arm pose by pose, each move confirmed with its target shown in blue. Keep the tool free: nothing may touch it. Save or Apply the result at the end.&lt;/p&gt;</source>
        <translation>&lt;h3&gt;Calibration&lt;/h3&gt;&lt;p&gt;&lt;b&gt;Calibrate tool…&lt;/b&gt; measures the tool's mass, centre of mass and offsets. The wizard moves the arm pose by pose, each move confirmed with its target shown in blue. Keep the tool free: nothing may touch it. Save or Apply the result at the end.&lt;/p&gt;</translation>
    </message>
    <message>
        <location filename="../widgets/help_menu.cpp" line="93" />
        <source>&lt;h3&gt;Cleaning&lt;/h3&gt;&lt;p&gt;In &lt;b&gt;Clean shoe&lt;/b&gt;, &lt;b&gt;Preview&lt;/b&gt; plans the strokes over the shoe (nothing moves). Starting asks with the strokes, the time and the force; the brush runs while the arm presses the shoe. The coverage is drawn green (brushed) and red. After a stop, acknowledge it and the console asks whether to resume.&lt;/p&gt;</source>
        <translation>&lt;h3&gt;Cleaning&lt;/h3&gt;&lt;p&gt;In &lt;b&gt;Clean shoe&lt;/b&gt;, &lt;b&gt;Preview&lt;/b&gt; plans the strokes over the shoe (nothing moves). Starting asks with the strokes, the time and the force; the brush runs while the arm presses the shoe. The coverage is drawn green (brushed) and red. After a stop, acknowledge it and the console asks whether to resume.&lt;/p&gt;</translation>
    </message>
    <message>
        <location filename="../widgets/help_menu.cpp" line="97" />
        <source>&lt;h3&gt;Recording&lt;/h3&gt;&lt;p&gt;In &lt;b&gt;Recording&lt;/b&gt; choose a folder and start: every control cycle goes to samples.csv, with meta.json beside it. Experiments and cleanings record their own runs as well.&lt;/p&gt;</source>
        <translation>&lt;h3&gt;Recording&lt;/h3&gt;&lt;p&gt;In &lt;b&gt;Recording&lt;/b&gt; choose a folder and start: every control cycle goes to samples.csv, with meta.json beside it. Experiments and cleanings record their own runs as well.&lt;/p&gt;</translation>
    </message>
    <message>
        <location filename="../widgets/help_menu.cpp" line="101" />
        <source>Left drag</source>
        <translation>Left drag</translation>
    </message>
    <message>
        <location filename="../widgets/help_menu.cpp" line="101" />
        <source>Orbits the view around its centre</source>
        <translation>Orbits the view around its centre</translation>
    </message>
    <message>
        <location filename="../widgets/help_menu.cpp" line="102" />
        <source>Right or middle drag</source>
        <translation>Right or middle drag</translation>
    </message>
    <message>
        <location filename="../widgets/help_menu.cpp" line="102" />
        <source>Pans the view</source>
        <translation>Pans the view</translation>
    </message>
    <message>
        <location filename="../widgets/help_menu.cpp" line="102" />
        <source>Wheel</source>
        <translation>Wheel</translation>
    </message>
    <message>
        <location filename="../widgets/help_menu.cpp" line="102" />
        <source>Zooms in and out</source>
        <translation>Zooms in and out</translation>
    </message>
    <message>
        <location filename="../widgets/help_menu.cpp" line="104" />
        <source>&lt;p&gt;The arm is drawn from the measured joints, the commanded arm as a translucent ghost, a target the console asks about in blue, and the external force as an arrow at the flange.&lt;/p&gt;</source>
        <translation>&lt;p&gt;The arm is drawn from the measured joints, the commanded arm as a translucent ghost, a target the console asks about in blue, and the external force as an arrow at the flange.&lt;/p&gt;</translation>
    </message>
    <message>
        <location filename="../widgets/help_menu.cpp" line="131" />
        <source>Close</source>
        <translation>Close</translation>
    </message>
    <message>
        <location filename="../widgets/help_menu.cpp" line="143" />
        <source>&amp;Help</source>
        <translation>&amp;Help</translation>
    </message>
    <message>
        <location filename="../widgets/help_menu.cpp" line="144" />
        <source>Operator &amp;guide</source>
        <translation>Operator &amp;guide</translation>
    </message>
    <message>
        <location filename="../widgets/help_menu.cpp" line="145" />
        <source>&amp;Keyboard shortcuts</source>
        <translation>&amp;Keyboard shortcuts</translation>
    </message>
    <message>
        <location filename="../widgets/help_menu.cpp" line="146" />
        <source>3D view: &amp;mouse controls</source>
        <translation>3D view: &amp;mouse controls</translation>
    </message>
    <message>
        <location filename="../widgets/help_menu.cpp" line="147" />
        <source>&amp;About Capek Console</source>
        <translation>&amp;About Capek Console</translation>
    </message>
</context>
<context>
    <name>capek::console::MainWindow</name>
    <message>
        <location filename="../widgets/main_window.cpp" line="223" />
        <source>Capek Console — %1</source>
        <translation>Capek Console — %1</translation>
    </message>
    <message>
        <location filename="../widgets/main_window.cpp" line="224" />
        <source>Main toolbar</source>
        <translation>Main toolbar</translation>
    </message>
    <message>
        <location filename="../widgets/main_window.cpp" line="225" />
        <source>SOFTWARE STOP (Esc)</source>
        <translation>SOFTWARE STOP (Esc)</translation>
    </message>
    <message>
        <location filename="../widgets/main_window.cpp" line="226" />
        <source>Software stop: the console latches a stop; this is not the hardware emergency stop</source>
        <translation>Software stop: the console latches a stop; this is not the hardware emergency stop</translation>
    </message>
    <message>
        <location filename="../widgets/main_window.cpp" line="227" />
        <source>Acknowledge</source>
        <translation>Acknowledge</translation>
    </message>
    <message>
        <location filename="../widgets/main_window.cpp" line="229" />
        <source>3D view</source>
        <translation>3D view</translation>
    </message>
    <message>
        <location filename="../widgets/main_window.cpp" line="234" />
        <source>Recording</source>
        <translation>Recording</translation>
    </message>
    <message>
        <location filename="../widgets/main_window.cpp" line="112" />
        <source>Open recording</source>
        <translation>Open recording</translation>
    </message>
    <message>
        <location filename="../widgets/main_window.cpp" line="113" />
        <source>Sample records (*.csv);;All files (*)</source>
        <translation>Sample records (*.csv);;All files (*)</translation>
    </message>
    <message>
        <location filename="../widgets/main_window.cpp" line="228" />
        <source>Safety</source>
        <translation>Safety</translation>
    </message>
    <message>
        <location filename="../widgets/main_window.cpp" line="230" />
        <source>Stiffness</source>
        <translation>Stiffness</translation>
    </message>
    <message>
        <location filename="../widgets/main_window.cpp" line="231" />
        <source>Experiments</source>
        <translation>Experiments</translation>
    </message>
    <message>
        <location filename="../widgets/main_window.cpp" line="232" />
        <source>Cleaning</source>
        <translation>Cleaning</translation>
    </message>
    <message>
        <location filename="../widgets/main_window.cpp" line="233" />
        <source>Brush</source>
        <translation>Brush</translation>
    </message>
    <message>
        <location filename="../widgets/main_window.cpp" line="235" />
        <source>Connection</source>
        <translation>Connection</translation>
    </message>
    <message>
        <location filename="../widgets/main_window.cpp" line="236" />
        <source>&amp;File</source>
        <translation>&amp;File</translation>
    </message>
    <message>
        <location filename="../widgets/main_window.cpp" line="237" />
        <source>&amp;Open recording…</source>
        <translation>&amp;Open recording…</translation>
    </message>
    <message>
        <location filename="../widgets/main_window.cpp" line="238" />
        <source>&amp;Quit</source>
        <translation>&amp;Quit</translation>
    </message>
    <message>
        <location filename="../widgets/main_window.cpp" line="239" />
        <source>&amp;View</source>
        <translation>&amp;View</translation>
    </message>
    <message>
        <location filename="../widgets/main_window.cpp" line="240" />
        <source>&amp;Language</source>
        <translation>&amp;Language</translation>
    </message>
    <message>
        <location filename="../widgets/main_window.cpp" line="241" />
        <source>&amp;Settings</source>
        <translation>&amp;Settings</translation>
    </message>
    <message>
        <location filename="../widgets/main_window.cpp" line="242" />
        <source>OpenGL plot series (from the next start)</source>
        <translation>OpenGL plot series (from the next start)</translation>
    </message>
    <message>
        <location filename="../widgets/main_window.cpp" line="243" />
        <source>Check connection…</source>
        <translation>Check connection…</translation>
    </message>
    <message>
        <location filename="../widgets/main_window.cpp" line="245" />
        <source>Over FRI only (--robot): a monitor-only check of the robot and its link</source>
        <translation>Over FRI only (--robot): a monitor-only check of the robot and its link</translation>
    </message>
    <message>
        <location filename="../widgets/main_window.cpp" line="246" />
        <source>A monitor-only check of the robot and its link before anything moves (nothing moves)</source>
        <translation>A monitor-only check of the robot and its link before anything moves (nothing moves)</translation>
    </message>
    <message>
        <location filename="../widgets/main_window.cpp" line="247" />
        <source>Calibrate tool…</source>
        <translation>Calibrate tool…</translation>
    </message>
    <message>
        <location filename="../widgets/main_window.cpp" line="248" />
        <source>Measure the tool's mass, centre of mass and offsets (the arm moves, after confirmation)</source>
        <translation>Measure the tool's mass, centre of mass and offsets (the arm moves, after confirmation)</translation>
    </message>
    <message>
        <location filename="../widgets/main_window.cpp" line="255" />
        <source>Settings %1</source>
        <translation>Settings %1</translation>
    </message>
    <message>
        <location filename="../widgets/main_window.cpp" line="258" />
        <source>Session t = %1 s</source>
        <translation>Session t = %1 s</translation>
    </message>
    <message>
        <location filename="../widgets/main_window.cpp" line="259" />
        <source>The console session's clock; a console recording's t_s column is the same clock</source>
        <translation>The console session's clock; a console recording's t_s column is the same clock</translation>
    </message>
    <message>
        <location filename="../widgets/main_window.cpp" line="261" />
        <source>● REC %1</source>
        <translation>● REC %1</translation>
    </message>
    <message>
        <location filename="../widgets/main_window.cpp" line="280" />
        <source>the recording to %1 is stopped</source>
        <translation>the recording to %1 is stopped</translation>
    </message>
    <message>
        <location filename="../widgets/main_window.cpp" line="281" />
        <source>the experiment is aborted</source>
        <translation>the experiment is aborted</translation>
    </message>
    <message>
        <location filename="../widgets/main_window.cpp" line="282" />
        <source>the tool calibration is aborted</source>
        <translation>the tool calibration is aborted</translation>
    </message>
    <message>
        <location filename="../widgets/main_window.cpp" line="283" />
        <source>the shoe cleaning is aborted</source>
        <translation>the shoe cleaning is aborted</translation>
    </message>
    <message>
        <location filename="../widgets/main_window.cpp" line="380" />
        <source>Quit Capek Console?</source>
        <translation>Quit Capek Console?</translation>
    </message>
    <message>
        <location filename="../widgets/main_window.cpp" line="381" />
        <source>Quitting now: %1. The arm holds where it is when the console ends.

Quit anyway?</source>
        <translation>Quitting now: %1. The arm holds where it is when the console ends.

Quit anyway?</translation>
    </message>
</context>
<context>
    <name>capek::console::PlotPanel</name>
    <message>
        <location filename="../widgets/plot_panel.cpp" line="212" />
        <source>Window</source>
        <translation>Window</translation>
    </message>
    <message>
        <location filename="../widgets/plot_panel.cpp" line="213" />
        <source>Resume</source>
        <translation>Resume</translation>
    </message>
    <message>
        <location filename="../widgets/plot_panel.cpp" line="213" />
        <source>Pause</source>
        <translation>Pause</translation>
    </message>
    <message>
        <location filename="../widgets/plot_panel.cpp" line="214" />
        <source>PAUSED — the plots stand still at t = %1 s while the robot runs on; Resume follows it live</source>
        <translation>PAUSED — the plots stand still at t = %1 s while the robot runs on; Resume follows it live</translation>
    </message>
    <message>
        <location filename="../widgets/plot_panel.cpp" line="217" />
        <source>Scroll back</source>
        <translation>Scroll back</translation>
    </message>
    <message>
        <location filename="../widgets/plot_panel.cpp" line="218" />
        <source>How many seconds the plots show</source>
        <translation>How many seconds the plots show</translation>
    </message>
    <message>
        <location filename="../widgets/plot_panel.cpp" line="219" />
        <source>Freezes the plots (control and recording go on); then scroll back</source>
        <translation>Freezes the plots (control and recording go on); then scroll back</translation>
    </message>
    <message>
        <location filename="../widgets/plot_panel.cpp" line="220" />
        <source>Back in time while paused, in 0.1 s steps</source>
        <translation>Back in time while paused, in 0.1 s steps</translation>
    </message>
    <message>
        <location filename="../widgets/plot_panel.cpp" line="221" />
        <source>Wrench at the flange (tool-compensated) [N, Nm]</source>
        <translation>Wrench at the flange (tool-compensated) [N, Nm]</translation>
    </message>
    <message>
        <location filename="../widgets/plot_panel.cpp" line="222" />
        <source>External joint torques τ_ext [Nm]</source>
        <translation>External joint torques τ_ext [Nm]</translation>
    </message>
    <message>
        <location filename="../widgets/plot_panel.cpp" line="223" />
        <source>Joint positions [°]</source>
        <translation>Joint positions [°]</translation>
    </message>
    <message>
        <location filename="../widgets/plot_panel.cpp" line="223" />
        <source>Deflection x_d (light) and p − r (dark) [mm]</source>
        <translation>Deflection x_d (light) and p − r (dark) [mm]</translation>
    </message>
    <message>
        <location filename="../widgets/plot_panel.cpp" line="224" />
        <source>Wrench</source>
        <translation>Wrench</translation>
    </message>
    <message>
        <location filename="../widgets/plot_panel.cpp" line="224" />
        <source>τ_ext</source>
        <translation>τ_ext</translation>
    </message>
    <message>
        <location filename="../widgets/plot_panel.cpp" line="224" />
        <source>Deflection</source>
        <translation>Deflection</translation>
    </message>
    <message>
        <location filename="../widgets/plot_panel.cpp" line="224" />
        <source>Joints</source>
        <translation>Joints</translation>
    </message>
    <message>
        <location filename="../widgets/plot_panel.cpp" line="227" />
        <source>time [s]</source>
        <translation>time [s]</translation>
    </message>
    <message>
        <location filename="../widgets/plot_panel.cpp" line="231" />
        <source>The curves this plot shows</source>
        <translation>The curves this plot shows</translation>
    </message>
</context>
<context>
    <name>capek::console::RecordingPanel</name>
    <message>
        <location filename="../widgets/recording_panel.cpp" line="55" />
        <source>Recording folder</source>
        <translation>Recording folder</translation>
    </message>
    <message>
        <location filename="../widgets/recording_panel.cpp" line="102" />
        <source>Recording (CSV + meta.json)</source>
        <translation>Recording (CSV + meta.json)</translation>
    </message>
    <message>
        <location filename="../widgets/recording_panel.cpp" line="103" />
        <source>Folder</source>
        <translation>Folder</translation>
    </message>
    <message>
        <location filename="../widgets/recording_panel.cpp" line="104" />
        <source>Browse…</source>
        <translation>Browse…</translation>
    </message>
    <message>
        <location filename="../widgets/recording_panel.cpp" line="105" />
        <source>Each recording goes into a new subfolder of this one</source>
        <translation>Each recording goes into a new subfolder of this one</translation>
    </message>
    <message>
        <location filename="../widgets/recording_panel.cpp" line="106" />
        <source>Choose the folder</source>
        <translation>Choose the folder</translation>
    </message>
    <message>
        <location filename="../widgets/recording_panel.cpp" line="107" />
        <source>Every sample into samples.csv, the run's settings into meta.json</source>
        <translation>Every sample into samples.csv, the run's settings into meta.json</translation>
    </message>
    <message>
        <location filename="../widgets/recording_panel.cpp" line="108" />
        <source>Samples the recorder could not keep; anything but 0 means a gap in the file</source>
        <translation>Samples the recorder could not keep; anything but 0 means a gap in the file</translation>
    </message>
    <message>
        <location filename="../widgets/recording_panel.cpp" line="115" />
        <source>Stop recording</source>
        <translation>Stop recording</translation>
    </message>
    <message>
        <location filename="../widgets/recording_panel.cpp" line="115" />
        <source>Start recording</source>
        <translation>Start recording</translation>
    </message>
    <message>
        <location filename="../widgets/recording_panel.cpp" line="116" />
        <source>Recording to %1</source>
        <translation>Recording to %1</translation>
    </message>
    <message>
        <location filename="../widgets/recording_panel.cpp" line="117" />
        <source>Not recording</source>
        <translation>Not recording</translation>
    </message>
    <message>
        <location filename="../widgets/recording_panel.cpp" line="117" />
        <source>Last recording: %1</source>
        <translation>Last recording: %1</translation>
    </message>
    <message>
        <location filename="../widgets/recording_panel.cpp" line="118" />
        <source>Samples: %1</source>
        <translation>Samples: %1</translation>
    </message>
    <message>
        <location filename="../widgets/recording_panel.cpp" line="119" />
        <source>Drops: %1</source>
        <translation>Drops: %1</translation>
    </message>
    <message>
        <location filename="../widgets/recording_panel.cpp" line="121" />
        <source>File size: %1</source>
        <translation>File size: %1</translation>
    </message>
</context>
<context>
    <name>capek::console::ReplayPlots</name>
    <message>
        <location filename="../widgets/replay_plots.cpp" line="90" />
        <source>Wrench at the flange (raw, no controller columns) [N, Nm]</source>
        <translation>Wrench at the flange (raw, no controller columns) [N, Nm]</translation>
    </message>
    <message>
        <location filename="../widgets/replay_plots.cpp" line="91" />
        <source>Wrench at the flange (tool-compensated) [N, Nm]</source>
        <translation>Wrench at the flange (tool-compensated) [N, Nm]</translation>
    </message>
    <message>
        <location filename="../widgets/replay_plots.cpp" line="92" />
        <source>External joint torques τ_ext [Nm]</source>
        <translation>External joint torques τ_ext [Nm]</translation>
    </message>
    <message>
        <location filename="../widgets/replay_plots.cpp" line="93" />
        <source>Deflection x_d (light) and p − r (dark) [mm]</source>
        <translation>Deflection x_d (light) and p − r (dark) [mm]</translation>
    </message>
    <message>
        <location filename="../widgets/replay_plots.cpp" line="93" />
        <source>Joint positions [°]</source>
        <translation>Joint positions [°]</translation>
    </message>
    <message>
        <location filename="../widgets/replay_plots.cpp" line="99" />
        <source>time [s]</source>
        <translation>time [s]</translation>
    </message>
</context>
<context>
    <name>capek::console::ReplayWindow</name>
    <message>
        <location filename="../widgets/replay_window.cpp" line="171" />
        <source>Replay — %1</source>
        <translation>Replay — %1</translation>
    </message>
    <message>
        <location filename="../widgets/replay_window.cpp" line="174" />
        <location filename="../widgets/replay_window.cpp" line="180" />
        <source>Opening %1…</source>
        <translation>Opening %1…</translation>
    </message>
    <message>
        <location filename="../widgets/replay_window.cpp" line="212" />
        <source>Not opened: %1 has no rows</source>
        <translation>Not opened: %1 has no rows</translation>
    </message>
    <message>
        <location filename="../widgets/replay_window.cpp" line="212" />
        <source>Not opened: %1</source>
        <translation>Not opened: %1</translation>
    </message>
    <message>
        <location filename="../widgets/replay_window.cpp" line="214" />
        <source>Opened up to the last good line (%1 rows kept): %2</source>
        <translation>Opened up to the last good line (%1 rows kept): %2</translation>
    </message>
    <message>
        <location filename="../widgets/replay_window.cpp" line="216" />
        <source>The last line was cut off and is left out: %1</source>
        <translation>The last line was cut off and is left out: %1</translation>
    </message>
    <message>
        <location filename="../widgets/replay_window.cpp" line="229" />
        <source>Second recording not opened: %1</source>
        <translation>Second recording not opened: %1</translation>
    </message>
    <message>
        <location filename="../widgets/replay_window.cpp" line="237" />
        <source>Second recording opened up to the last good line: %1</source>
        <translation>Second recording opened up to the last good line: %1</translation>
    </message>
    <message>
        <location filename="../widgets/replay_window.cpp" line="264" />
        <source>(a recording lacks this mark: at t = 0)</source>
        <translation>(a recording lacks this mark: at t = 0)</translation>
    </message>
    <message>
        <location filename="../widgets/replay_window.cpp" line="266" />
        <source>second: %1, shifted %2 s %3</source>
        <translation>second: %1, shifted %2 s %3</translation>
    </message>
    <message>
        <location filename="../widgets/replay_window.cpp" line="338" />
        <source>t = %1 s / %2 s</source>
        <translation>t = %1 s / %2 s</translation>
    </message>
    <message>
        <location filename="../widgets/replay_window.cpp" line="343" />
        <source>row %1</source>
        <translation>row %1</translation>
    </message>
    <message>
        <location filename="../widgets/replay_window.cpp" line="344" />
        <source>brush on</source>
        <translation>brush on</translation>
    </message>
    <message>
        <location filename="../widgets/replay_window.cpp" line="344" />
        <source>brush off</source>
        <translation>brush off</translation>
    </message>
    <message>
        <location filename="../widgets/replay_window.cpp" line="345" />
        <source>E-STOP</source>
        <translation>E-STOP</translation>
    </message>
    <message>
        <location filename="../widgets/replay_window.cpp" line="346" />
        <source>fault %1</source>
        <translation>fault %1</translation>
    </message>
    <message>
        <location filename="../widgets/replay_window.cpp" line="346" />
        <source>no fault</source>
        <translation>no fault</translation>
    </message>
    <message>
        <location filename="../widgets/replay_window.cpp" line="384" />
        <location filename="../widgets/replay_window.cpp" line="396" />
        <source>nothing to export</source>
        <translation>nothing to export</translation>
    </message>
    <message>
        <location filename="../widgets/replay_window.cpp" line="388" />
        <source>cannot write %1</source>
        <translation>cannot write %1</translation>
    </message>
    <message>
        <location filename="../widgets/replay_window.cpp" line="408" />
        <source>Second recording</source>
        <translation>Second recording</translation>
    </message>
    <message>
        <location filename="../widgets/replay_window.cpp" line="409" />
        <source>Sample records (*.csv);;All files (*)</source>
        <translation>Sample records (*.csv);;All files (*)</translation>
    </message>
    <message>
        <location filename="../widgets/replay_window.cpp" line="414" />
        <source>Export the visible range as PNG</source>
        <translation>Export the visible range as PNG</translation>
    </message>
    <message>
        <location filename="../widgets/replay_window.cpp" line="415" />
        <source>PNG images (*.png)</source>
        <translation>PNG images (*.png)</translation>
    </message>
    <message>
        <location filename="../widgets/replay_window.cpp" line="418" />
        <source>Saved %1</source>
        <translation>Saved %1</translation>
    </message>
    <message>
        <location filename="../widgets/replay_window.cpp" line="418" />
        <location filename="../widgets/replay_window.cpp" line="428" />
        <source>Not saved: %1</source>
        <translation>Not saved: %1</translation>
    </message>
    <message>
        <location filename="../widgets/replay_window.cpp" line="422" />
        <source>Export the visible range as CSV</source>
        <translation>Export the visible range as CSV</translation>
    </message>
    <message>
        <location filename="../widgets/replay_window.cpp" line="423" />
        <source>Sample records (*.csv)</source>
        <translation>Sample records (*.csv)</translation>
    </message>
    <message>
        <location filename="../widgets/replay_window.cpp" line="427" />
        <source>Saved %1 rows to %2</source>
        <translation>Saved %1 rows to %2</translation>
    </message>
    <message>
        <location filename="../widgets/replay_window.cpp" line="457" />
        <source>Pause</source>
        <translation>Pause</translation>
    </message>
    <message>
        <location filename="../widgets/replay_window.cpp" line="457" />
        <source>Play</source>
        <translation>Play</translation>
    </message>
    <message>
        <location filename="../widgets/replay_window.cpp" line="458" />
        <source>Speed</source>
        <translation>Speed</translation>
    </message>
    <message>
        <location filename="../widgets/replay_window.cpp" line="459" />
        <source>Window</source>
        <translation>Window</translation>
    </message>
    <message>
        <location filename="../widgets/replay_window.cpp" line="464" />
        <source>whole</source>
        <translation>whole</translation>
    </message>
    <message>
        <location filename="../widgets/replay_window.cpp" line="469" />
        <source>Second recording…</source>
        <translation>Second recording…</translation>
    </message>
    <message>
        <location filename="../widgets/replay_window.cpp" line="470" />
        <source>aligned</source>
        <translation>aligned</translation>
    </message>
    <message>
        <location filename="../widgets/replay_window.cpp" line="471" />
        <source>at t = 0</source>
        <translation>at t = 0</translation>
    </message>
    <message>
        <location filename="../widgets/replay_window.cpp" line="471" />
        <source>at brush on</source>
        <translation>at brush on</translation>
    </message>
    <message>
        <location filename="../widgets/replay_window.cpp" line="471" />
        <source>at the first fault</source>
        <translation>at the first fault</translation>
    </message>
    <message>
        <location filename="../widgets/replay_window.cpp" line="471" />
        <source>at the first e-stop</source>
        <translation>at the first e-stop</translation>
    </message>
    <message>
        <location filename="../widgets/replay_window.cpp" line="473" />
        <source>3D view (replay)</source>
        <translation>3D view (replay)</translation>
    </message>
    <message>
        <location filename="../widgets/replay_window.cpp" line="474" />
        <source>Recording</source>
        <translation>Recording</translation>
    </message>
    <message>
        <location filename="../widgets/replay_window.cpp" line="475" />
        <source>Report</source>
        <translation>Report</translation>
    </message>
    <message>
        <location filename="../widgets/replay_window.cpp" line="476" />
        <source>&amp;File</source>
        <translation>&amp;File</translation>
    </message>
    <message>
        <location filename="../widgets/replay_window.cpp" line="477" />
        <source>Open a second recording…</source>
        <translation>Open a second recording…</translation>
    </message>
    <message>
        <location filename="../widgets/replay_window.cpp" line="478" />
        <source>Export the visible range as PNG…</source>
        <translation>Export the visible range as PNG…</translation>
    </message>
    <message>
        <location filename="../widgets/replay_window.cpp" line="479" />
        <source>Export the visible range as CSV…</source>
        <translation>Export the visible range as CSV…</translation>
    </message>
    <message>
        <location filename="../widgets/replay_window.cpp" line="480" />
        <source>&amp;Close</source>
        <translation>&amp;Close</translation>
    </message>
</context>
<context>
    <name>capek::console::SafetyPanel</name>
    <message>
        <location filename="../widgets/safety_panel.cpp" line="122" />
        <source>Safety state</source>
        <translation>Safety state</translation>
    </message>
    <message>
        <location filename="../widgets/safety_panel.cpp" line="123" />
        <source>smartPAD e-stop</source>
        <translation>smartPAD e-stop</translation>
    </message>
    <message>
        <location filename="../widgets/safety_panel.cpp" line="124" />
        <source>External e-stop, channel A (signals 1, 2)</source>
        <translation>External e-stop, channel A (signals 1, 2)</translation>
    </message>
    <message>
        <location filename="../widgets/safety_panel.cpp" line="125" />
        <source>External e-stop, channel B (signals 10, 11)</source>
        <translation>External e-stop, channel B (signals 10, 11)</translation>
    </message>
    <message>
        <location filename="../widgets/safety_panel.cpp" line="126" />
        <source>Partner robot circuit</source>
        <translation>Partner robot circuit</translation>
    </message>
    <message>
        <location filename="../widgets/safety_panel.cpp" line="127" />
        <source>Robot safety state</source>
        <translation>Robot safety state</translation>
    </message>
    <message>
        <location filename="../widgets/safety_panel.cpp" line="128" />
        <source>Operation mode</source>
        <translation>Operation mode</translation>
    </message>
    <message>
        <location filename="../widgets/safety_panel.cpp" line="129" />
        <source>Drives (A1…A7)</source>
        <translation>Drives (A1…A7)</translation>
    </message>
    <message>
        <location filename="../widgets/safety_panel.cpp" line="130" />
        <source>Link session</source>
        <translation>Link session</translation>
    </message>
    <message>
        <location filename="../widgets/safety_panel.cpp" line="131" />
        <source>Link quality</source>
        <translation>Link quality</translation>
    </message>
    <message>
        <location filename="../widgets/safety_panel.cpp" line="132" />
        <source>Supervisor (latched)</source>
        <translation>Supervisor (latched)</translation>
    </message>
    <message>
        <location filename="../widgets/safety_panel.cpp" line="133" />
        <source>Stop causes now</source>
        <translation>Stop causes now</translation>
    </message>
    <message>
        <location filename="../widgets/safety_panel.cpp" line="134" />
        <source>Simulated cell: hardware inputs</source>
        <translation>Simulated cell: hardware inputs</translation>
    </message>
    <message>
        <location filename="../widgets/safety_panel.cpp" line="135" />
        <source>Simulated cell: hardware inputs (not available over FRI)</source>
        <translation>Simulated cell: hardware inputs (not available over FRI)</translation>
    </message>
    <message>
        <location filename="../widgets/safety_panel.cpp" line="136" />
        <source>Press smartPAD e-stop</source>
        <translation>Press smartPAD e-stop</translation>
    </message>
    <message>
        <location filename="../widgets/safety_panel.cpp" line="137" />
        <source>Open external channel A</source>
        <translation>Open external channel A</translation>
    </message>
    <message>
        <location filename="../widgets/safety_panel.cpp" line="138" />
        <source>Open external channel B</source>
        <translation>Open external channel B</translation>
    </message>
    <message>
        <location filename="../widgets/safety_panel.cpp" line="139" />
        <source>Press partner's e-stop</source>
        <translation>Press partner's e-stop</translation>
    </message>
    <message>
        <location filename="../widgets/safety_panel.cpp" line="140" />
        <source>Jumper plug fitted (robots apart)</source>
        <translation>Jumper plug fitted (robots apart)</translation>
    </message>
    <message>
        <location filename="../widgets/safety_panel.cpp" line="141" />
        <source>The stop's first cause, kept until Acknowledge</source>
        <translation>The stop's first cause, kept until Acknowledge</translation>
    </message>
    <message>
        <location filename="../widgets/safety_panel.cpp" line="142" />
        <source>What still stops the arm: Acknowledge succeeds once this is none</source>
        <translation>What still stops the arm: Acknowledge succeeds once this is none</translation>
    </message>
    <message>
        <location filename="../widgets/safety_panel.cpp" line="143" />
        <source>As if the smartPAD's emergency stop were pressed</source>
        <translation>As if the smartPAD's emergency stop were pressed</translation>
    </message>
    <message>
        <location filename="../widgets/safety_panel.cpp" line="144" />
        <source>As if the external e-stop's first circuit were open</source>
        <translation>As if the external e-stop's first circuit were open</translation>
    </message>
    <message>
        <location filename="../widgets/safety_panel.cpp" line="145" />
        <source>As if the external e-stop's second circuit were open</source>
        <translation>As if the external e-stop's second circuit were open</translation>
    </message>
    <message>
        <location filename="../widgets/safety_panel.cpp" line="146" />
        <source>As if the partner robot's emergency stop were pressed</source>
        <translation>As if the partner robot's emergency stop were pressed</translation>
    </message>
    <message>
        <location filename="../widgets/safety_panel.cpp" line="147" />
        <source>Without the plug and without the cross-link the partner circuit is open</source>
        <translation>Without the plug and without the cross-link the partner circuit is open</translation>
    </message>
    <message>
        <location filename="../widgets/safety_panel.cpp" line="148" />
        <source>The I/O box's signals as the robot reports them, live</source>
        <translation>The I/O box's signals as the robot reports them, live</translation>
    </message>
    <message>
        <location filename="../widgets/safety_panel.cpp" line="149" />
        <source>I/O box (40 signals)</source>
        <translation>I/O box (40 signals)</translation>
    </message>
    <message>
        <location filename="../widgets/safety_panel.cpp" line="150" />
        <source>No.</source>
        <translation>No.</translation>
    </message>
    <message>
        <location filename="../widgets/safety_panel.cpp" line="150" />
        <source>Signal</source>
        <translation>Signal</translation>
    </message>
    <message>
        <location filename="../widgets/safety_panel.cpp" line="150" />
        <source>Value</source>
        <translation>Value</translation>
    </message>
    <message>
        <location filename="../widgets/safety_panel.cpp" line="156" />
        <source>PRESSED</source>
        <translation>PRESSED</translation>
    </message>
    <message>
        <location filename="../widgets/safety_panel.cpp" line="156" />
        <source>released</source>
        <translation>released</translation>
    </message>
    <message>
        <location filename="../widgets/safety_panel.cpp" line="158" />
        <location filename="../widgets/safety_panel.cpp" line="164" />
        <source>OPEN (stop)</source>
        <translation>OPEN (stop)</translation>
    </message>
    <message>
        <location filename="../widgets/safety_panel.cpp" line="158" />
        <location filename="../widgets/safety_panel.cpp" line="164" />
        <source>closed</source>
        <translation>closed</translation>
    </message>
    <message>
        <location filename="../widgets/safety_panel.cpp" line="163" />
        <source>jumper plug</source>
        <translation>jumper plug</translation>
    </message>
    <message>
        <location filename="../widgets/safety_panel.cpp" line="163" />
        <source>cross-link</source>
        <translation>cross-link</translation>
    </message>
    <message>
        <location filename="../widgets/safety_panel.cpp" line="174" />
        <source>all %1</source>
        <translation>all %1</translation>
    </message>
    <message>
        <location filename="../widgets/safety_panel.cpp" line="185" />
        <location filename="../widgets/safety_panel.cpp" line="186" />
        <source>none</source>
        <translation>none</translation>
    </message>
</context>
<context>
    <name>capek::console::SettingsEditor</name>
    <message>
        <location filename="../widgets/settings_editor.cpp" line="172" />
        <location filename="../widgets/settings_editor.cpp" line="175" />
        <location filename="../widgets/settings_editor.cpp" line="186" />
        <source>Load controller settings</source>
        <translation>Load controller settings</translation>
    </message>
    <message>
        <location filename="../widgets/settings_editor.cpp" line="173" />
        <source>YAML (*.yaml *.yml);;All files (*)</source>
        <translation>YAML (*.yaml *.yml);;All files (*)</translation>
    </message>
    <message>
        <location filename="../widgets/settings_editor.cpp" line="178" />
        <location filename="../widgets/settings_editor.cpp" line="181" />
        <source>Save controller settings</source>
        <translation>Save controller settings</translation>
    </message>
    <message>
        <location filename="../widgets/settings_editor.cpp" line="179" />
        <source>YAML (*.yaml *.yml)</source>
        <translation>YAML (*.yaml *.yml)</translation>
    </message>
    <message>
        <location filename="../widgets/settings_editor.cpp" line="267" />
        <source>Compliance controller</source>
        <translation>Compliance controller</translation>
    </message>
    <message>
        <location filename="../widgets/settings_editor.cpp" line="268" />
        <source>Mode</source>
        <translation>Mode</translation>
    </message>
    <message>
        <location filename="../widgets/settings_editor.cpp" line="269" />
        <source>thesis (joint P regulator)</source>
        <translation>thesis (joint P regulator)</translation>
    </message>
    <message>
        <location filename="../widgets/settings_editor.cpp" line="270" />
        <source>robust (Cartesian admittance)</source>
        <translation>robust (Cartesian admittance)</translation>
    </message>
    <message>
        <location filename="../widgets/settings_editor.cpp" line="271" />
        <source>Stiffness K (x y z | rx ry rz)</source>
        <translation>Stiffness K (x y z | rx ry rz)</translation>
    </message>
    <message>
        <location filename="../widgets/settings_editor.cpp" line="271" />
        <source>Joint gains K_p (A1…A7)</source>
        <translation>Joint gains K_p (A1…A7)</translation>
    </message>
    <message>
        <location filename="../widgets/settings_editor.cpp" line="272" />
        <source>Virtual mass M (robust mode)</source>
        <translation>Virtual mass M (robust mode)</translation>
    </message>
    <message>
        <location filename="../widgets/settings_editor.cpp" line="272" />
        <source>Damping ratio ζ (robust mode)</source>
        <translation>Damping ratio ζ (robust mode)</translation>
    </message>
    <message>
        <location filename="../widgets/settings_editor.cpp" line="273" />
        <source>Force reference F_ref</source>
        <translation>Force reference F_ref</translation>
    </message>
    <message>
        <location filename="../widgets/settings_editor.cpp" line="274" />
        <source>N/m | Nm/rad</source>
        <translation>N/m | Nm/rad</translation>
    </message>
    <message>
        <location filename="../widgets/settings_editor.cpp" line="274" />
        <source>1</source>
        <translation>1</translation>
    </message>
    <message>
        <location filename="../widgets/settings_editor.cpp" line="274" />
        <source>kg | kg·m²</source>
        <translation>kg | kg·m²</translation>
    </message>
    <message>
        <location filename="../widgets/settings_editor.cpp" line="274" />
        <source>N | Nm</source>
        <translation>N | Nm</translation>
    </message>
    <message>
        <location filename="../widgets/settings_editor.cpp" line="277" />
        <source>thesis: the thesis's joint P regulator; robust: the Cartesian admittance, stable at any stiffness</source>
        <translation>thesis: the thesis's joint P regulator; robust: the Cartesian admittance, stable at any stiffness</translation>
    </message>
    <message>
        <location filename="../widgets/settings_editor.cpp" line="278" />
        <source>Send these settings to the control loop, which takes them at its next cycle</source>
        <translation>Send these settings to the control loop, which takes them at its next cycle</translation>
    </message>
    <message>
        <location filename="../widgets/settings_editor.cpp" line="279" />
        <source>Back to the settings the loop runs with</source>
        <translation>Back to the settings the loop runs with</translation>
    </message>
    <message>
        <location filename="../widgets/settings_editor.cpp" line="280" />
        <source>Read settings from a YAML file into the editor; nothing is applied until Apply</source>
        <translation>Read settings from a YAML file into the editor; nothing is applied until Apply</translation>
    </message>
    <message>
        <location filename="../widgets/settings_editor.cpp" line="281" />
        <source>Write the editor's settings to a YAML file</source>
        <translation>Write the editor's settings to a YAML file</translation>
    </message>
    <message>
        <location filename="../widgets/settings_editor.cpp" line="282" />
        <source>Apply</source>
        <translation>Apply</translation>
    </message>
    <message>
        <location filename="../widgets/settings_editor.cpp" line="283" />
        <source>Revert</source>
        <translation>Revert</translation>
    </message>
    <message>
        <location filename="../widgets/settings_editor.cpp" line="284" />
        <source>Load…</source>
        <translation>Load…</translation>
    </message>
    <message>
        <location filename="../widgets/settings_editor.cpp" line="285" />
        <source>Save…</source>
        <translation>Save…</translation>
    </message>
    <message>
        <location filename="../widgets/settings_editor.cpp" line="286" />
        <source>Last used: %1</source>
        <translation>Last used: %1</translation>
    </message>
    <message>
        <location filename="../widgets/settings_editor.cpp" line="288" />
        <source>Load</source>
        <translation>Load</translation>
    </message>
    <message>
        <location filename="../widgets/settings_editor.cpp" line="289" />
        <source>Load it into the editor; the loop keeps its settings until Apply</source>
        <translation>Load it into the editor; the loop keeps its settings until Apply</translation>
    </message>
    <message>
        <location filename="../widgets/settings_editor.cpp" line="290" />
        <source>Dismiss</source>
        <translation>Dismiss</translation>
    </message>
    <message>
        <location filename="../widgets/settings_editor.cpp" line="291" />
        <location filename="../widgets/settings_editor.cpp" line="421" />
        <source>Applied at t = %1 s</source>
        <translation>Applied at t = %1 s</translation>
    </message>
    <message>
        <location filename="../widgets/settings_editor.cpp" line="297" />
        <source>stiffness %1</source>
        <translation>stiffness %1</translation>
    </message>
    <message>
        <location filename="../widgets/settings_editor.cpp" line="298" />
        <source>joint gain K_p A%1</source>
        <translation>joint gain K_p A%1</translation>
    </message>
    <message>
        <location filename="../widgets/settings_editor.cpp" line="299" />
        <source>virtual mass %1</source>
        <translation>virtual mass %1</translation>
    </message>
    <message>
        <location filename="../widgets/settings_editor.cpp" line="300" />
        <source>damping ratio %1</source>
        <translation>damping ratio %1</translation>
    </message>
    <message>
        <location filename="../widgets/settings_editor.cpp" line="301" />
        <source>force reference %1</source>
        <translation>force reference %1</translation>
    </message>
    <message>
        <location filename="../widgets/settings_editor.cpp" line="308" />
        <source>How hard the tool resists being pushed on this axis (robust mode): lower is softer</source>
        <translation>How hard the tool resists being pushed on this axis (robust mode): lower is softer</translation>
    </message>
    <message>
        <location filename="../widgets/settings_editor.cpp" line="310" />
        <source>The joint's position gain in the thesis's regulator (thesis mode): higher follows the force faster</source>
        <translation>The joint's position gain in the thesis's regulator (thesis mode): higher follows the force faster</translation>
    </message>
    <message>
        <location filename="../widgets/settings_editor.cpp" line="312" />
        <source>The admittance's virtual mass on this axis (robust mode): lower reacts faster</source>
        <translation>The admittance's virtual mass on this axis (robust mode): lower reacts faster</translation>
    </message>
    <message>
        <location filename="../widgets/settings_editor.cpp" line="314" />
        <source>The damping ratio on this axis (robust mode): 1 settles without overshoot</source>
        <translation>The damping ratio on this axis (robust mode): 1 settles without overshoot</translation>
    </message>
    <message>
        <location filename="../widgets/settings_editor.cpp" line="316" />
        <source>The force or torque the tool is held at on this axis</source>
        <translation>The force or torque the tool is held at on this axis</translation>
    </message>
    <message>
        <location filename="../widgets/settings_editor.cpp" line="323" />
        <source>Nm/rad</source>
        <translation>Nm/rad</translation>
    </message>
    <message>
        <location filename="../widgets/settings_editor.cpp" line="323" />
        <source>N/m</source>
        <translation>N/m</translation>
    </message>
    <message>
        <location filename="../widgets/settings_editor.cpp" line="324" />
        <source>kg·m²</source>
        <translation>kg·m²</translation>
    </message>
    <message>
        <location filename="../widgets/settings_editor.cpp" line="324" />
        <source>kg</source>
        <translation>kg</translation>
    </message>
    <message>
        <location filename="../widgets/settings_editor.cpp" line="325" />
        <source>Nm</source>
        <translation>Nm</translation>
    </message>
    <message>
        <location filename="../widgets/settings_editor.cpp" line="325" />
        <source>N</source>
        <translation>N</translation>
    </message>
    <message>
        <location filename="../widgets/settings_editor.cpp" line="333" />
        <source>%1: must be a finite number</source>
        <translation>%1: must be a finite number</translation>
    </message>
    <message>
        <location filename="../widgets/settings_editor.cpp" line="335" />
        <source>%1: %2 is above the maximum %3</source>
        <translation>%1: %2 is above the maximum %3</translation>
    </message>
    <message>
        <location filename="../widgets/settings_editor.cpp" line="336" />
        <source>%1: %2 is below the minimum %3</source>
        <translation>%1: %2 is below the minimum %3</translation>
    </message>
    <message>
        <location filename="../widgets/settings_editor.cpp" line="360" />
        <source>%1: '%2' is not a number</source>
        <translation>%1: '%2' is not a number</translation>
    </message>
    <message>
        <location filename="../widgets/settings_editor.cpp" line="386" />
        <source>Problems (%1): fix them to apply</source>
        <translation>Problems (%1): fix them to apply</translation>
    </message>
    <message>
        <location filename="../widgets/settings_editor.cpp" line="405" />
        <source>Not applied</source>
        <translation>Not applied</translation>
    </message>
    <message>
        <location filename="../widgets/settings_editor.cpp" line="411" />
        <source>Applying…</source>
        <translation>Applying…</translation>
    </message>
    <message>
        <location filename="../widgets/settings_editor.cpp" line="425" />
        <source>Active settings: %1 — edited: %2 (not applied)</source>
        <translation>Active settings: %1 — edited: %2 (not applied)</translation>
    </message>
    <message>
        <location filename="../widgets/settings_editor.cpp" line="426" />
        <source>Active settings: %1</source>
        <translation>Active settings: %1</translation>
    </message>
    <message>
        <location filename="../widgets/settings_editor.cpp" line="445" />
        <source>the edited settings are not valid: %1</source>
        <translation>the edited settings are not valid: %1</translation>
    </message>
</context>
<context>
    <name>capek::console::StopBanner</name>
    <message>
        <location filename="../widgets/stop_banner.cpp" line="72" />
        <source>Acknowledge</source>
        <translation>Acknowledge</translation>
    </message>
    <message>
        <location filename="../widgets/stop_banner.cpp" line="73" />
        <source>Clears a latched stop once its cause is gone (resets the cabinet first)</source>
        <translation>Clears a latched stop once its cause is gone (resets the cabinet first)</translation>
    </message>
    <message>
        <location filename="../widgets/stop_banner.cpp" line="109" />
        <source>Datagrams refused: %1</source>
        <translation>Datagrams refused: %1</translation>
    </message>
    <message>
        <location filename="../widgets/stop_banner.cpp" line="105" />
        <source>WAITING for the robot's FRI session</source>
        <translation>WAITING for the robot's FRI session</translation>
    </message>
    <message>
        <location filename="../widgets/stop_banner.cpp" line="92" />
        <source>T1: the flange at most %1 mm/s</source>
        <translation>T1: the flange at most %1 mm/s</translation>
    </message>
    <message>
        <location filename="../widgets/stop_banner.cpp" line="99" />
        <source>REFUSED: the robot's FRI period is %1 ms, at which the console's settings are not valid</source>
        <translation>REFUSED: the robot's FRI period is %1 ms, at which the console's settings are not valid</translation>
    </message>
    <message>
        <location filename="../widgets/stop_banner.cpp" line="101" />
        <source>Nothing is commanded: the robot is answered with its own position. %1. Change the settings, or the FRI application's send period, and start it again.</source>
        <translation>Nothing is commanded: the robot is answered with its own position. %1. Change the settings, or the FRI application's send period, and start it again.</translation>
    </message>
    <message>
        <location filename="../widgets/stop_banner.cpp" line="106" />
        <source>Start the FRI application on the smartPAD; nothing moves until it is commanding</source>
        <translation>Start the FRI application on the smartPAD; nothing moves until it is commanding</translation>
    </message>
    <message>
        <location filename="../widgets/stop_banner.cpp" line="112" />
        <source>WAITING FOR CONFIRMATION: %1</source>
        <translation>WAITING FOR CONFIRMATION: %1</translation>
    </message>
    <message>
        <location filename="../widgets/stop_banner.cpp" line="115" />
        <source>Nothing new starts until you answer the question; what runs goes on meanwhile</source>
        <translation>Nothing new starts until you answer the question; what runs goes on meanwhile</translation>
    </message>
    <message>
        <location filename="../widgets/stop_banner.cpp" line="119" />
        <source>STOPPED: %1</source>
        <translation>STOPPED: %1</translation>
    </message>
    <message>
        <location filename="../widgets/stop_banner.cpp" line="127" />
        <source>No cause remains: Acknowledge lets motion resume</source>
        <translation>No cause remains: Acknowledge lets motion resume</translation>
    </message>
    <message>
        <location filename="../widgets/stop_banner.cpp" line="128" />
        <source>Acknowledge refused: %1</source>
        <translation>Acknowledge refused: %1</translation>
    </message>
    <message>
        <location filename="../widgets/stop_banner.cpp" line="129" />
        <source>Present now: %1</source>
        <translation>Present now: %1</translation>
    </message>
    <message>
        <location filename="../widgets/stop_banner.cpp" line="135" />
        <source>the simulated cabinet's stop, which Acknowledge resets first</source>
        <translation>the simulated cabinet's stop, which Acknowledge resets first</translation>
    </message>
    <message>
        <location filename="../widgets/stop_banner.cpp" line="137" />
        <source>Latched at %1 s: %2</source>
        <translation>Latched at %1 s: %2</translation>
    </message>
    <message>
        <location filename="../widgets/stop_banner.cpp" line="139" />
        <source>Latched: %1</source>
        <translation>Latched: %1</translation>
    </message>
    <message>
        <location filename="../widgets/stop_banner.cpp" line="142" />
        <source>RUNNING — shoe cleaning in progress</source>
        <translation>RUNNING — shoe cleaning in progress</translation>
    </message>
    <message>
        <location filename="../widgets/stop_banner.cpp" line="143" />
        <source>Software stop (Esc) stops it; after the Acknowledge you are asked whether to resume</source>
        <translation>Software stop (Esc) stops it; after the Acknowledge you are asked whether to resume</translation>
    </message>
    <message>
        <location filename="../widgets/stop_banner.cpp" line="145" />
        <source>RUNNING — experiment in progress</source>
        <translation>RUNNING — experiment in progress</translation>
    </message>
    <message>
        <location filename="../widgets/stop_banner.cpp" line="146" />
        <location filename="../widgets/stop_banner.cpp" line="149" />
        <source>Software stop (Esc) aborts it</source>
        <translation>Software stop (Esc) aborts it</translation>
    </message>
    <message>
        <location filename="../widgets/stop_banner.cpp" line="148" />
        <source>RUNNING — tool calibration in progress</source>
        <translation>RUNNING — tool calibration in progress</translation>
    </message>
    <message>
        <location filename="../widgets/stop_banner.cpp" line="151" />
        <source>RUNNING — moving to %1, %2 s left</source>
        <translation>RUNNING — moving to %1, %2 s left</translation>
    </message>
    <message>
        <location filename="../widgets/stop_banner.cpp" line="152" />
        <source>Software stop (Esc) stops the arm where it is</source>
        <translation>Software stop (Esc) stops the arm where it is</translation>
    </message>
    <message>
        <location filename="../widgets/stop_banner.cpp" line="153" />
        <source>A question is open: %1</source>
        <translation>A question is open: %1</translation>
    </message>
    <message>
        <location filename="../widgets/stop_banner.cpp" line="156" />
        <source>RUNNING — motion allowed</source>
        <translation>RUNNING — motion allowed</translation>
    </message>
    <message>
        <location filename="../widgets/stop_banner.cpp" line="157" />
        <source>No stop latched</source>
        <translation>No stop latched</translation>
    </message>
    <message>
        <location filename="../widgets/stop_banner.cpp" line="160" />
        <source>smartPAD e-stop pressed</source>
        <translation>smartPAD e-stop pressed</translation>
    </message>
    <message>
        <location filename="../widgets/stop_banner.cpp" line="161" />
        <source>external e-stop open</source>
        <translation>external e-stop open</translation>
    </message>
    <message>
        <location filename="../widgets/stop_banner.cpp" line="162" />
        <source>partner circuit open</source>
        <translation>partner circuit open</translation>
    </message>
    <message>
        <location filename="../widgets/stop_banner.cpp" line="166" />
        <source>cabinet: %1</source>
        <translation>cabinet: %1</translation>
    </message>
    <message>
        <location filename="../widgets/stop_banner.cpp" line="167" />
        <source>Hardware e-stops: all released</source>
        <translation>Hardware e-stops: all released</translation>
    </message>
    <message>
        <location filename="../widgets/stop_banner.cpp" line="168" />
        <source>Hardware: %1</source>
        <translation>Hardware: %1</translation>
    </message>
    <message>
        <location filename="../widgets/stop_banner.cpp" line="178" />
        <source>● Recording to %1 — %2, %3 samples, %4 dropped</source>
        <translation>● Recording to %1 — %2, %3 samples, %4 dropped</translation>
    </message>
</context>
<context>
    <name>capek::console::TimingPanel</name>
    <message>
        <location filename="../widgets/timing_panel.cpp" line="57" />
        <source>Connection and timing</source>
        <translation>Connection and timing</translation>
    </message>
    <message>
        <location filename="../widgets/timing_panel.cpp" line="58" />
        <source>The time the console takes for one cycle: control and publishing</source>
        <translation>The time the console takes for one cycle: control and publishing</translation>
    </message>
    <message>
        <location filename="../widgets/timing_panel.cpp" line="59" />
        <source>How far the interval between two states is from the period</source>
        <translation>How far the interval between two states is from the period</translation>
    </message>
    <message>
        <location filename="../widgets/timing_panel.cpp" line="60" />
        <source>From a datagram's arrival to the reply sent</source>
        <translation>From a datagram's arrival to the reply sent</translation>
    </message>
    <message>
        <location filename="../widgets/timing_panel.cpp" line="61" />
        <source>The display's own copy: its drops affect neither control nor recording</source>
        <translation>The display's own copy: its drops affect neither control nor recording</translation>
    </message>
    <message>
        <location filename="../widgets/timing_panel.cpp" line="72" />
        <source>simulated cell, paced to the wall clock</source>
        <translation>simulated cell, paced to the wall clock</translation>
    </message>
    <message>
        <location filename="../widgets/timing_panel.cpp" line="73" />
        <source>simulated cell, as fast as it runs</source>
        <translation>simulated cell, as fast as it runs</translation>
    </message>
    <message>
        <location filename="../widgets/timing_panel.cpp" line="74" />
        <source>Connected to: %1 (%2)</source>
        <translation>Connected to: %1 (%2)</translation>
    </message>
    <message>
        <location filename="../widgets/timing_panel.cpp" line="76" />
        <source>Period: %1 ms</source>
        <translation>Period: %1 ms</translation>
    </message>
    <message>
        <location filename="../widgets/timing_panel.cpp" line="77" />
        <source>Period: %1 ms (the robot's FRI period, followed)</source>
        <translation>Period: %1 ms (the robot's FRI period, followed)</translation>
    </message>
    <message>
        <location filename="../widgets/timing_panel.cpp" line="79" />
        <source>Cycle cost: median %1 µs, p99 %2 µs</source>
        <translation>Cycle cost: median %1 µs, p99 %2 µs</translation>
    </message>
    <message>
        <location filename="../widgets/timing_panel.cpp" line="82" />
        <source>Cycle jitter: median %1 µs, p99 %2 µs</source>
        <translation>Cycle jitter: median %1 µs, p99 %2 µs</translation>
    </message>
    <message>
        <location filename="../widgets/timing_panel.cpp" line="90" />
        <source>Session: %1, quality %2</source>
        <translation>Session: %1, quality %2</translation>
    </message>
    <message>
        <location filename="../widgets/timing_panel.cpp" line="91" />
        <source>Session: none — waiting for the robot (%1 lost so far)</source>
        <translation>Session: none — waiting for the robot (%1 lost so far)</translation>
    </message>
    <message>
        <location filename="../widgets/timing_panel.cpp" line="93" />
        <source>Reply latency: p50 %1 µs, p99.9 %2 µs (%3 replies, %4 late, %5 dropped)</source>
        <translation>Reply latency: p50 %1 µs, p99.9 %2 µs (%3 replies, %4 late, %5 dropped)</translation>
    </message>
    <message>
        <location filename="../widgets/timing_panel.cpp" line="100" />
        <source>Reply latency: — (no reply yet)</source>
        <translation>Reply latency: — (no reply yet)</translation>
    </message>
    <message>
        <location filename="../widgets/timing_panel.cpp" line="102" />
        <source>Session: embedded, always commanding</source>
        <translation>Session: embedded, always commanding</translation>
    </message>
    <message>
        <location filename="../widgets/timing_panel.cpp" line="103" />
        <source>Link latency: — (embedded simulation, no network)</source>
        <translation>Link latency: — (embedded simulation, no network)</translation>
    </message>
    <message>
        <location filename="../widgets/timing_panel.cpp" line="105" />
        <source>GUI: drains every %1 ms, %2 samples dropped by the GUI ring</source>
        <translation>GUI: drains every %1 ms, %2 samples dropped by the GUI ring</translation>
    </message>
</context>
<context>
    <name>main</name>
    <message>
        <location filename="../app/capek-console/main.cpp" line="86" />
        <source>Capek Console cannot start</source>
        <translation>Capek Console cannot start</translation>
    </message>
    <message>
        <location filename="../app/capek-console/main.cpp" line="88" />
        <source>The start options are listed by capek-console --help.</source>
        <translation>The start options are listed by capek-console --help.</translation>
    </message>
    <message>
        <location filename="../app/capek-console/main.cpp" line="104" />
        <source>expected a number in [%1, %2], got '%3'</source>
        <translation>expected a number in [%1, %2], got '%3'</translation>
    </message>
    <message>
        <location filename="../app/capek-console/main.cpp" line="163" />
        <source>unexpected argument (see --help)</source>
        <translation>unexpected argument (see --help)</translation>
    </message>
    <message>
        <location filename="../app/capek-console/main.cpp" line="166" />
        <source>embedded simulated cell</source>
        <translation>embedded simulated cell</translation>
    </message>
    <message>
        <location filename="../app/capek-console/main.cpp" line="168" />
        <location filename="../app/capek-console/main.cpp" line="170" />
        <source>only with --robot</source>
        <translation>only with --robot</translation>
    </message>
    <message>
        <location filename="../app/capek-console/main.cpp" line="176" />
        <source>expected HOST[:PORT] with a port in 1…65535, got '%1'</source>
        <translation>expected HOST[:PORT] with a port in 1…65535, got '%1'</translation>
    </message>
    <message>
        <location filename="../widgets/texts.cpp" line="168" />
        <location filename="../app/capek-console/main.cpp" line="189" />
        <source>robot %1 over FRI %2</source>
        <translation>robot %1 over FRI %2</translation>
    </message>
    <message>
        <location filename="../widgets/texts.cpp" line="167" />
        <location filename="../app/capek-console/main.cpp" line="191" />
        <source>robot %1 over FRI</source>
        <translation>robot %1 over FRI</translation>
    </message>
    <message>
        <location filename="../app/capek-console/main.cpp" line="200" />
        <source>expected en or cs, got '%1'</source>
        <translation>expected en or cs, got '%1'</translation>
    </message>
    <message>
        <location filename="../app/capek-console/main.cpp" line="208" />
        <source>expected one of %1, got '%2'</source>
        <translation>expected one of %1, got '%2'</translation>
    </message>
</context>
</TS>