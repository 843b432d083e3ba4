<?xml version="1.0" encoding="utf-8"?>
<!DOCTYPE TS>
<TS version="2.1" language="cs_CZ">
<context>
    <name>Texts</name>
    <message>
        <location filename="../widgets/texts.cpp" line="7"/>
        <source>no stop</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../widgets/texts.cpp" line="8"/>
        <source>software stop (console)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../widgets/texts.cpp" line="9"/>
        <source>smartPAD emergency stop</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../widgets/texts.cpp" line="10"/>
        <source>external emergency stop</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../widgets/texts.cpp" line="11"/>
        <source>partner robot&apos;s emergency stop</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../widgets/texts.cpp" line="12"/>
        <source>robot safety stop</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../widgets/texts.cpp" line="13"/>
        <source>drives off</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../widgets/texts.cpp" line="14"/>
        <source>link silent</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../widgets/texts.cpp" line="15"/>
        <source>non-finite measurement</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../widgets/texts.cpp" line="16"/>
        <source>non-finite command</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../widgets/texts.cpp" line="17"/>
        <source>command step too large</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../widgets/texts.cpp" line="18"/>
        <source>joint limit margin</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../widgets/texts.cpp" line="19"/>
        <source>force/torque limit</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../widgets/texts.cpp" line="20"/>
        <source>connection quality too low</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../widgets/texts.cpp" line="21"/>
        <source>link lost</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../widgets/texts.cpp" line="23"/>
        <source>unknown (%1)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../widgets/texts.cpp" line="28"/>
        <source>normal</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../widgets/texts.cpp" line="29"/>
        <source>safety stop 0</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../widgets/texts.cpp" line="30"/>
        <source>safety stop 1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../widgets/texts.cpp" line="31"/>
        <source>safety stop 2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../widgets/texts.cpp" line="38"/>
        <source>T1 (reduced speed)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../widgets/texts.cpp" line="39"/>
        <source>T2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../widgets/texts.cpp" line="40"/>
        <source>automatic</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../widgets/texts.cpp" line="47"/>
        <source>off</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../widgets/texts.cpp" line="48"/>
        <source>switching</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../widgets/texts.cpp" line="49"/>
        <source>on</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../widgets/texts.cpp" line="56"/>
        <source>idle</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../widgets/texts.cpp" line="57"/>
        <source>monitoring (wait)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../widgets/texts.cpp" line="58"/>
        <source>monitoring (ready)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../widgets/texts.cpp" line="59"/>
        <source>commanding (wait)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../widgets/texts.cpp" line="60"/>
        <source>commanding (active)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../widgets/texts.cpp" line="67"/>
        <source>poor</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../widgets/texts.cpp" line="68"/>
        <source>fair</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../widgets/texts.cpp" line="69"/>
        <source>good</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../widgets/texts.cpp" line="70"/>
        <source>excellent</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>capek::console::BrushPanel</name>
    <message>
        <location filename="../widgets/brush_panel.cpp" line="35"/>
        <location filename="../widgets/brush_panel.cpp" line="51"/>
        <source>Brush motor</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../widgets/brush_panel.cpp" line="35"/>
        <source>Start the brush motor?</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../widgets/brush_panel.cpp" line="62"/>
        <source>Speed from the force spectrum: —</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../widgets/brush_panel.cpp" line="63"/>
        <source>Force noise: —</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../widgets/brush_panel.cpp" line="72"/>
        <source>Speed from the force spectrum: %1 rpm (%2 Hz, %3 N)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../widgets/brush_panel.cpp" line="77"/>
        <source>Speed from the force spectrum: no brush line</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../widgets/brush_panel.cpp" line="78"/>
        <source>Force noise (fx, σ over 2 s): %1 N</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../widgets/brush_panel.cpp" line="84"/>
        <source>Switch brush OFF</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../widgets/brush_panel.cpp" line="84"/>
        <source>Switch brush ON…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../widgets/brush_panel.cpp" line="86"/>
        <source>Commanded output: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../widgets/brush_panel.cpp" line="86"/>
        <location filename="../widgets/brush_panel.cpp" line="87"/>
        <source>on</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../widgets/brush_panel.cpp" line="86"/>
        <location filename="../widgets/brush_panel.cpp" line="87"/>
        <source>off</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../widgets/brush_panel.cpp" line="87"/>
        <source>Reported by the robot: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../widgets/brush_panel.cpp" line="91"/>
        <source>Notch filter: following the brush frequency</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../widgets/brush_panel.cpp" line="92"/>
        <source>Notch filter: idle (brush off or notch disabled)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../widgets/brush_panel.cpp" line="93"/>
        <source>Simulated rotor speed (for comparison): %1 rpm</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>capek::console::ControllerFacade</name>
    <message>
        <location filename="../widgets/controller_facade.cpp" line="94"/>
        <source>unknown pose &apos;%1&apos;</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../widgets/controller_facade.cpp" line="99"/>
        <source>no built-in tool for the cell&apos;s mount</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../widgets/controller_facade.cpp" line="141"/>
        <source>period_s: must be the link&apos;s period, %1 s</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../widgets/controller_facade.cpp" line="186"/>
        <location filename="../widgets/controller_facade.cpp" line="222"/>
        <source>the robot is stopped: acknowledge the stop first</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../widgets/controller_facade.cpp" line="190"/>
        <source>an experiment is running</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../widgets/controller_facade.cpp" line="194"/>
        <source>the target is outside the joint limits</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../widgets/controller_facade.cpp" line="218"/>
        <source>an experiment is already running</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../widgets/controller_facade.cpp" line="228"/>
        <source>cannot create %1: %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../widgets/controller_facade.cpp" line="315"/>
        <source>stopped before the experiment began</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../widgets/controller_facade.cpp" line="360"/>
        <source>%1: %2 mm (expected %3 mm), τ63 %4 s, overshoot %5%6
</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../widgets/controller_facade.cpp" line="366"/>
        <source> (not settled)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../widgets/controller_facade.cpp" line="367"/>
        <source>aborted: %1
</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../widgets/controller_facade.cpp" line="368"/>
        <source>%1 samples, %2 drops</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>capek::console::ExperimentsPanel</name>
    <message>
        <location filename="../widgets/experiments_panel.cpp" line="99"/>
        <source>Completed.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../widgets/experiments_panel.cpp" line="99"/>
        <source>Not completed.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../widgets/experiments_panel.cpp" line="113"/>
        <source>unknown pose %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../widgets/experiments_panel.cpp" line="116"/>
        <source>Move the robot</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../widgets/experiments_panel.cpp" line="116"/>
        <source>Move the arm to %1 now?</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../widgets/experiments_panel.cpp" line="122"/>
        <source>Simulated forces</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../widgets/experiments_panel.cpp" line="123"/>
        <source>The arm moves to P3, then forces of ±%1 N are simulated along %2. Start?</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../widgets/experiments_panel.cpp" line="136"/>
        <source>Running…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../widgets/experiments_panel.cpp" line="146"/>
        <source>Motion</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../widgets/experiments_panel.cpp" line="147"/>
        <source>Pose</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../widgets/experiments_panel.cpp" line="148"/>
        <source>Move…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../widgets/experiments_panel.cpp" line="149"/>
        <source>Simulated forces (thesis 9.4)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../widgets/experiments_panel.cpp" line="150"/>
        <source>Axis</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../widgets/experiments_panel.cpp" line="151"/>
        <source>Force</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../widgets/experiments_panel.cpp" line="152"/>
        <source>Hold each level</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../widgets/experiments_panel.cpp" line="153"/>
        <source>Output folder</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../widgets/experiments_panel.cpp" line="154"/>
        <source>Run…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../widgets/experiments_panel.cpp" line="155"/>
        <source>Abort</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../widgets/experiments_panel.cpp" line="156"/>
        <source>Open output folder</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../widgets/experiments_panel.cpp" line="168"/>
        <source>Acknowledge the stop first</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>capek::console::MainWindow</name>
    <message>
        <location filename="../widgets/main_window.cpp" line="151"/>
        <source>Capek Console — %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../widgets/main_window.cpp" line="152"/>
        <source>Main toolbar</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../widgets/main_window.cpp" line="153"/>
        <source>SOFTWARE STOP (Esc)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../widgets/main_window.cpp" line="154"/>
        <source>Software stop: the console latches a stop; this is not the hardware emergency stop</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../widgets/main_window.cpp" line="155"/>
        <source>Acknowledge</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../widgets/main_window.cpp" line="156"/>
        <source>Safety and I/O box</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../widgets/main_window.cpp" line="157"/>
        <source>3D view</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../widgets/main_window.cpp" line="158"/>
        <source>Stiffness and gains</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../widgets/main_window.cpp" line="159"/>
        <source>Motion and experiments</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../widgets/main_window.cpp" line="160"/>
        <source>Brush motor</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../widgets/main_window.cpp" line="161"/>
        <source>Recording</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../widgets/main_window.cpp" line="162"/>
        <source>Connection and timing</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../widgets/main_window.cpp" line="163"/>
        <source>&amp;File</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../widgets/main_window.cpp" line="164"/>
        <source>&amp;Quit</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../widgets/main_window.cpp" line="165"/>
        <source>&amp;View</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../widgets/main_window.cpp" line="166"/>
        <source>&amp;Language</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../widgets/main_window.cpp" line="167"/>
        <source>&amp;Settings</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../widgets/main_window.cpp" line="168"/>
        <source>OpenGL plot series (from the next start)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../widgets/main_window.cpp" line="173"/>
        <source>Settings %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../widgets/main_window.cpp" line="174"/>
        <source>t = %1 s</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>capek::console::PlotPanel</name>
    <message>
        <location filename="../widgets/plot_panel.cpp" line="161"/>
        <source>Window</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../widgets/plot_panel.cpp" line="162"/>
        <source>Resume</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../widgets/plot_panel.cpp" line="162"/>
        <source>Pause</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../widgets/plot_panel.cpp" line="163"/>
        <source>Scroll back</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../widgets/plot_panel.cpp" line="164"/>
        <source>Wrench at the flange (tool-compensated) [N, Nm]</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../widgets/plot_panel.cpp" line="164"/>
        <source>External joint torques τ_ext [Nm]</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../widgets/plot_panel.cpp" line="165"/>
        <source>Deflection x_d (dashed) and p − r (solid) [mm]</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../widgets/plot_panel.cpp" line="165"/>
        <source>Joint positions [°]</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../widgets/plot_panel.cpp" line="168"/>
        <source>time [s]</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../widgets/plot_panel.cpp" line="175"/>
        <source>Channels</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>capek::console::RecordingPanel</name>
    <message>
        <location filename="../widgets/recording_panel.cpp" line="54"/>
        <source>Recording folder</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../widgets/recording_panel.cpp" line="98"/>
        <source>Recording (CSV + meta.json)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../widgets/recording_panel.cpp" line="99"/>
        <source>Folder</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../widgets/recording_panel.cpp" line="100"/>
        <source>Browse…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../widgets/recording_panel.cpp" line="107"/>
        <source>Stop recording</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../widgets/recording_panel.cpp" line="107"/>
        <source>Start recording</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../widgets/recording_panel.cpp" line="108"/>
        <source>Recording to %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../widgets/recording_panel.cpp" line="109"/>
        <source>Not recording</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../widgets/recording_panel.cpp" line="109"/>
        <source>Last recording: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../widgets/recording_panel.cpp" line="110"/>
        <source>Samples: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../widgets/recording_panel.cpp" line="111"/>
        <source>Drops: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../widgets/recording_panel.cpp" line="113"/>
        <source>File size: %1</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>capek::console::SafetyPanel</name>
    <message>
        <location filename="../widgets/safety_panel.cpp" line="96"/>
        <source>Safety state</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../widgets/safety_panel.cpp" line="97"/>
        <source>smartPAD e-stop</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../widgets/safety_panel.cpp" line="98"/>
        <source>External e-stop, channel A (signals 1, 2)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../widgets/safety_panel.cpp" line="99"/>
        <source>External e-stop, channel B (signals 10, 11)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../widgets/safety_panel.cpp" line="100"/>
        <source>Partner robot circuit</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../widgets/safety_panel.cpp" line="101"/>
        <source>Robot safety state</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../widgets/safety_panel.cpp" line="102"/>
        <source>Operation mode</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../widgets/safety_panel.cpp" line="103"/>
        <source>Drives (A1…A7)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../widgets/safety_panel.cpp" line="104"/>
        <source>Link session</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../widgets/safety_panel.cpp" line="105"/>
        <source>Link quality</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../widgets/safety_panel.cpp" line="106"/>
        <source>Supervisor (latched)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../widgets/safety_panel.cpp" line="107"/>
        <source>Simulated cell: hardware inputs</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../widgets/safety_panel.cpp" line="108"/>
        <source>Press smartPAD e-stop</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../widgets/safety_panel.cpp" line="109"/>
        <source>Open external channel A</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../widgets/safety_panel.cpp" line="110"/>
        <source>Open external channel B</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../widgets/safety_panel.cpp" line="111"/>
        <source>Press partner&apos;s e-stop</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../widgets/safety_panel.cpp" line="112"/>
        <source>Jumper plug fitted (robots apart)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../widgets/safety_panel.cpp" line="113"/>
        <source>I/O box (40 signals)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../widgets/safety_panel.cpp" line="114"/>
        <source>No.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../widgets/safety_panel.cpp" line="114"/>
        <source>Signal</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../widgets/safety_panel.cpp" line="114"/>
        <source>Value</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../widgets/safety_panel.cpp" line="120"/>
        <source>PRESSED</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../widgets/safety_panel.cpp" line="120"/>
        <source>released</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../widgets/safety_panel.cpp" line="122"/>
        <location filename="../widgets/safety_panel.cpp" line="128"/>
        <source>OPEN (stop)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../widgets/safety_panel.cpp" line="122"/>
        <location filename="../widgets/safety_panel.cpp" line="128"/>
        <source>closed</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../widgets/safety_panel.cpp" line="127"/>
        <source>jumper plug</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../widgets/safety_panel.cpp" line="127"/>
        <source>cross-link</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../widgets/safety_panel.cpp" line="143"/>
        <source>none</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>capek::console::SettingsEditor</name>
    <message>
        <location filename="../widgets/settings_editor.cpp" line="83"/>
        <location filename="../widgets/settings_editor.cpp" line="86"/>
        <source>Load controller settings</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../widgets/settings_editor.cpp" line="84"/>
        <source>YAML (*.yaml *.yml);;All files (*)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../widgets/settings_editor.cpp" line="89"/>
        <location filename="../widgets/settings_editor.cpp" line="92"/>
        <source>Save controller settings</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../widgets/settings_editor.cpp" line="90"/>
        <source>YAML (*.yaml *.yml)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../widgets/settings_editor.cpp" line="141"/>
        <source>Compliance controller</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../widgets/settings_editor.cpp" line="142"/>
        <source>Mode</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../widgets/settings_editor.cpp" line="143"/>
        <source>thesis (joint P regulator)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../widgets/settings_editor.cpp" line="144"/>
        <source>robust (Cartesian admittance)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../widgets/settings_editor.cpp" line="145"/>
        <source>Stiffness K (x y z | rx ry rz)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../widgets/settings_editor.cpp" line="145"/>
        <source>Joint gains K_p (A1…A7)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../widgets/settings_editor.cpp" line="146"/>
        <source>Virtual mass M (robust mode)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../widgets/settings_editor.cpp" line="146"/>
        <source>Damping ratio ζ (robust mode)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../widgets/settings_editor.cpp" line="147"/>
        <source>Force reference F_ref</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../widgets/settings_editor.cpp" line="148"/>
        <source>N/m | Nm/rad</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../widgets/settings_editor.cpp" line="148"/>
        <source>1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../widgets/settings_editor.cpp" line="148"/>
        <source>kg | kg·m²</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../widgets/settings_editor.cpp" line="148"/>
        <source>N | Nm</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../widgets/settings_editor.cpp" line="153"/>
        <source>Apply</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../widgets/settings_editor.cpp" line="154"/>
        <source>Revert</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../widgets/settings_editor.cpp" line="155"/>
        <source>Load…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../widgets/settings_editor.cpp" line="156"/>
        <source>Save…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../widgets/settings_editor.cpp" line="179"/>
        <source>%1[%2]: not a number</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../widgets/settings_editor.cpp" line="217"/>
        <source>Active settings: %1 — edited: %2 (not applied)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../widgets/settings_editor.cpp" line="218"/>
        <source>Active settings: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../widgets/settings_editor.cpp" line="236"/>
        <source>the edited settings are not valid: %1</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>capek::console::StopBanner</name>
    <message>
        <location filename="../widgets/stop_banner.cpp" line="51"/>
        <source>Acknowledge</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../widgets/stop_banner.cpp" line="52"/>
        <source>Clears a latched stop once its cause is gone (resets the cabinet first)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../widgets/stop_banner.cpp" line="64"/>
        <source>STOPPED: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../widgets/stop_banner.cpp" line="67"/>
        <source>Acknowledge refused: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../widgets/stop_banner.cpp" line="70"/>
        <source>RUNNING — experiment in progress</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../widgets/stop_banner.cpp" line="71"/>
        <source>Software stop (Esc) aborts it</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../widgets/stop_banner.cpp" line="73"/>
        <source>RUNNING — motion allowed</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../widgets/stop_banner.cpp" line="74"/>
        <source>No stop latched</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../widgets/stop_banner.cpp" line="77"/>
        <source>smartPAD e-stop pressed</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../widgets/stop_banner.cpp" line="78"/>
        <source>external e-stop open</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../widgets/stop_banner.cpp" line="79"/>
        <source>partner circuit open</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../widgets/stop_banner.cpp" line="80"/>
        <source>cabinet: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../widgets/stop_banner.cpp" line="81"/>
        <source>Hardware e-stops: all released</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../widgets/stop_banner.cpp" line="81"/>
        <source>Hardware: %1</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>capek::console::TimingPanel</name>
    <message>
        <location filename="../widgets/timing_panel.cpp" line="50"/>
        <source>Connection and timing</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../widgets/timing_panel.cpp" line="56"/>
        <source>Connected to: %1 (%2)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../widgets/timing_panel.cpp" line="57"/>
        <source>Period: %1 ms</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../widgets/timing_panel.cpp" line="58"/>
        <source>Cycle cost: median %1 µs, p99 %2 µs</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../widgets/timing_panel.cpp" line="61"/>
        <source>Cycle jitter: median %1 µs, p99 %2 µs</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../widgets/timing_panel.cpp" line="64"/>
        <source>Link latency: — (embedded simulation, no network)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../widgets/timing_panel.cpp" line="65"/>
        <source>GUI: drains every %1 ms, %2 samples dropped by the GUI ring</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>main</name>
    <message>
        <location filename="../app/capek-console/main.cpp" line="114"/>
        <source>embedded simulated cell</source>
        <translation type="unfinished"></translation>
    </message>
</context>
</TS>
