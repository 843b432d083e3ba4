<?xml version='1.0' encoding='utf-8'?>
<TS version="2.1" language="cs_CZ">
<context>
    <name>Replay</name>
    <message>
        <location filename="../widgets/replay_data.cpp" line="36" />
        <source>%1: no samples.csv in this folder</source>
        <translation>%1: v této složce není samples.csv</translation>
    </message>
    <message>
        <location filename="../widgets/replay_data.cpp" line="37" />
        <source>%1: no samples.csv, and %2 other CSV files: open one of them</source>
        <translation>%1: není tu samples.csv, ale %2 jiné soubory CSV: otevřete jeden z nich</translation>
    </message>
    <message>
        <location filename="../widgets/replay_data.cpp" line="47" />
        <source>%1: no such file or folder</source>
        <translation>%1: takový soubor ani složka neexistuje</translation>
    </message>
    <message>
        <location filename="../widgets/replay_data.cpp" line="71" />
        <source>no meta.json beside the CSV: settings, tool and fault codes unknown</source>
        <translation>vedle CSV není meta.json: nastavení, nástroj a kódy poruch nejsou známy</translation>
    </message>
</context>
<context>
    <name>ReplayInfo</name>
    <message>
        <location filename="../widgets/replay_info.cpp" line="31" />
        <source>File</source>
        <translation>Soubor</translation>
    </message>
    <message>
        <location filename="../widgets/replay_info.cpp" line="32" />
        <source>CSV</source>
        <translation>CSV</translation>
    </message>
    <message>
        <location filename="../widgets/replay_info.cpp" line="33" />
        <source>Rows</source>
        <translation>Řádky</translation>
    </message>
    <message>
        <location filename="../widgets/replay_info.cpp" line="34" />
        <source>Time</source>
        <translation>Čas</translation>
    </message>
    <message>
        <location filename="../widgets/replay_info.cpp" line="34" />
        <source>%1 s to %2 s</source>
        <translation>%1 s až %2 s</translation>
    </message>
    <message>
        <location filename="../widgets/replay_info.cpp" line="35" />
        <source>Columns</source>
        <translation>Sloupce</translation>
    </message>
    <message>
        <location filename="../widgets/replay_info.cpp" line="37" />
        <source>meta.json</source>
        <translation>meta.json</translation>
    </message>
    <message>
        <location filename="../widgets/replay_info.cpp" line="45" />
        <source>Program</source>
        <translation>Program</translation>
    </message>
    <message>
        <location filename="../widgets/replay_info.cpp" line="46" />
        <source>Started (UTC)</source>
        <translation>Začátek (UTC)</translation>
    </message>
    <message>
        <location filename="../widgets/replay_info.cpp" line="49" />
        <source>Command line</source>
        <translation>Příkazový řádek</translation>
    </message>
    <message>
        <location filename="../widgets/replay_info.cpp" line="50" />
        <source>Period</source>
        <translation>Perioda</translation>
    </message>
    <message>
        <location filename="../widgets/replay_info.cpp" line="50" />
        <source>%1 ms</source>
        <translation>%1 ms</translation>
    </message>
    <message>
        <location filename="../widgets/replay_info.cpp" line="51" />
        <source>Robot</source>
        <translation>Robot</translation>
    </message>
    <message>
        <location filename="../widgets/replay_info.cpp" line="52" />
        <source>Tool</source>
        <translation>Nástroj</translation>
    </message>
    <message>
        <location filename="../widgets/replay_info.cpp" line="53" />
        <source>Controller mode</source>
        <translation>Režim regulátoru</translation>
    </message>
    <message>
        <location filename="../widgets/replay_info.cpp" line="53" />
        <source>none</source>
        <translation>žádné</translation>
    </message>
    <message>
        <location filename="../widgets/replay_info.cpp" line="54" />
        <source>Random seed</source>
        <translation>Náhodné semínko</translation>
    </message>
    <message>
        <location filename="../widgets/replay_info.cpp" line="57" />
        <source>Parameters</source>
        <translation>Parametry</translation>
    </message>
    <message>
        <location filename="../widgets/replay_info.cpp" line="66" />
        <source>Fault codes</source>
        <translation>Kódy poruch</translation>
    </message>
    <message>
        <location filename="../widgets/replay_info.cpp" line="72" />
        <source>Settings</source>
        <translation>Nastavení</translation>
    </message>
</context>
<context>
    <name>Texts</name>
    <message>
        <location filename="../widgets/texts.cpp" line="9" />
        <source>no stop</source>
        <translation>bez zastavení</translation>
    </message>
    <message>
        <location filename="../widgets/texts.cpp" line="10" />
        <source>software stop (console)</source>
        <translation>softwarové zastavení (konzole)</translation>
    </message>
    <message>
        <location filename="../widgets/texts.cpp" line="11" />
        <source>smartPAD emergency stop</source>
        <translation>nouzové zastavení smartPADu</translation>
    </message>
    <message>
        <location filename="../widgets/texts.cpp" line="12" />
        <source>external emergency stop</source>
        <translation>externí nouzové zastavení</translation>
    </message>
    <message>
        <location filename="../widgets/texts.cpp" line="13" />
        <source>partner robot's emergency stop</source>
        <translation>nouzové zastavení partnerského robotu</translation>
    </message>
    <message>
        <location filename="../widgets/texts.cpp" line="14" />
        <source>robot safety stop</source>
        <translation>bezpečnostní zastavení robotu</translation>
    </message>
    <message>
        <location filename="../widgets/texts.cpp" line="15" />
        <source>drives off</source>
        <translation>pohony vypnuty</translation>
    </message>
    <message>
        <location filename="../widgets/texts.cpp" line="16" />
        <source>link silent</source>
        <translation>spojení mlčí</translation>
    </message>
    <message>
        <location filename="../widgets/texts.cpp" line="17" />
        <source>non-finite measurement</source>
        <translation>nekonečné nebo neplatné měření</translation>
    </message>
    <message>
        <location filename="../widgets/texts.cpp" line="18" />
        <source>non-finite command</source>
        <translation>nekonečný nebo neplatný příkaz</translation>
    </message>
    <message>
        <location filename="../widgets/texts.cpp" line="19" />
        <source>command step too large</source>
        <translation>příliš velký krok příkazu</translation>
    </message>
    <message>
        <location filename="../widgets/texts.cpp" line="20" />
        <source>joint limit margin</source>
        <translation>rezerva u limitu kloubu</translation>
    </message>
    <message>
        <location filename="../widgets/texts.cpp" line="21" />
        <source>force/torque limit</source>
        <translation>limit síly/momentu</translation>
    </message>
    <message>
        <location filename="../widgets/texts.cpp" line="22" />
        <source>connection quality too low</source>
        <translation>příliš nízká kvalita spojení</translation>
    </message>
    <message>
        <location filename="../widgets/texts.cpp" line="23" />
        <source>link lost</source>
        <translation>spojení ztraceno</translation>
    </message>
    <message>
        <location filename="../widgets/texts.cpp" line="25" />
        <source>unknown (%1)</source>
        <translation>neznámý (%1)</translation>
    </message>
    <message>
        <location filename="../widgets/texts.cpp" line="30" />
        <source>normal</source>
        <translation>normální</translation>
    </message>
    <message>
        <location filename="../widgets/texts.cpp" line="31" />
        <source>safety stop 0</source>
        <translation>bezpečnostní zastavení 0</translation>
    </message>
    <message>
        <location filename="../widgets/texts.cpp" line="32" />
        <source>safety stop 1</source>
        <translation>bezpečnostní zastavení 1</translation>
    </message>
    <message>
        <location filename="../widgets/texts.cpp" line="33" />
        <source>safety stop 2</source>
        <translation>bezpečnostní zastavení 2</translation>
    </message>
    <message>
        <location filename="../widgets/texts.cpp" line="40" />
        <source>T1 (reduced speed)</source>
        <translation>T1 (snížená rychlost)</translation>
    </message>
    <message>
        <location filename="../widgets/texts.cpp" line="41" />
        <source>T2</source>
        <translation>T2</translation>
    </message>
    <message>
        <location filename="../widgets/texts.cpp" line="42" />
        <source>automatic</source>
        <translation>automatický</translation>
    </message>
    <message>
        <location filename="../widgets/texts.cpp" line="49" />
        <source>off</source>
        <translation>vyp.</translation>
    </message>
    <message>
        <location filename="../widgets/texts.cpp" line="50" />
        <source>switching</source>
        <translation>přepíná</translation>
    </message>
    <message>
        <location filename="../widgets/texts.cpp" line="51" />
        <source>on</source>
        <translation>zap.</translation>
    </message>
    <message>
        <location filename="../widgets/texts.cpp" line="58" />
        <source>idle</source>
        <translation>nečinné</translation>
    </message>
    <message>
        <location filename="../widgets/texts.cpp" line="59" />
        <source>monitoring (wait)</source>
        <translation>sledování (čeká)</translation>
    </message>
    <message>
        <location filename="../widgets/texts.cpp" line="60" />
        <source>monitoring (ready)</source>
        <translation>sledování (připraveno)</translation>
    </message>
    <message>
        <location filename="../widgets/texts.cpp" line="61" />
        <source>commanding (wait)</source>
        <translation>řízení (čeká)</translation>
    </message>
    <message>
        <location filename="../widgets/texts.cpp" line="62" />
        <source>commanding (active)</source>
        <translation>řízení (aktivní)</translation>
    </message>
    <message>
        <location filename="../widgets/texts.cpp" line="69" />
        <source>poor</source>
        <translation>špatná</translation>
    </message>
    <message>
        <location filename="../widgets/texts.cpp" line="70" />
        <source>fair</source>
        <translation>slušná</translation>
    </message>
    <message>
        <location filename="../widgets/texts.cpp" line="71" />
        <source>good</source>
        <translation>dobrá</translation>
    </message>
    <message>
        <location filename="../widgets/texts.cpp" line="72" />
        <source>excellent</source>
        <translation>výborná</translation>
    </message>
    <message>
        <location filename="../widgets/texts.cpp" line="83" />
        <source>sole</source>
        <translation>podešev</translation>
    </message>
    <message>
        <location filename="../widgets/texts.cpp" line="84" />
        <source>toe</source>
        <translation>špička</translation>
    </message>
    <message>
        <location filename="../widgets/texts.cpp" line="85" />
        <source>vamp</source>
        <translation>nárt</translation>
    </message>
    <message>
        <location filename="../widgets/texts.cpp" line="86" />
        <source>quarters</source>
        <translation>boky</translation>
    </message>
    <message>
        <location filename="../widgets/texts.cpp" line="87" />
        <source>heel</source>
        <translation>pata</translation>
    </message>
    <message>
        <location filename="../widgets/texts.cpp" line="94" />
        <source>about %1 s</source>
        <translation>asi %1 s</translation>
    </message>
    <message>
        <location filename="../widgets/texts.cpp" line="95" />
        <source>about %1 min</source>
        <translation>asi %1 min</translation>
    </message>
    <message>
        <location filename="../widgets/texts.cpp" line="96" />
        <source>about %1 min %2 s</source>
        <translation>asi %1 min %2 s</translation>
    </message>
    <message>
        <location filename="../widgets/texts.cpp" line="100" />
        <source>The arm's first target is shown in blue in the 3D view. Keep clear of the arm.</source>
        <translation>První cíl ramene je modře ve 3D pohledu. Nevstupujte do dosahu ramene.</translation>
    </message>
    <message>
        <location filename="../widgets/texts.cpp" line="102" />
        <source>Resume finding the shoe from touch %1 of %2? The brush stays still until the strokes.</source>
        <translation>Pokračovat v hledání boty od dotyku %1 z %2? Kartáč stojí až do tahů.</translation>
    </message>
    <message>
        <location filename="../widgets/texts.cpp" line="107" />
        <source>Resume from stroke %1 of %2 (%3)? The brush runs again, pressing %4 N.</source>
        <translation>Pokračovat od tahu %1 z %2 (%3)? Kartáč se znovu rozběhne, přítlak %4 N.</translation>
    </message>
    <message>
        <location filename="../widgets/texts.cpp" line="114" />
        <source>Find the shoe by touching it at %1 points, then brush it where it is: %2 strokes, %3, pressing %4 N, the brush running.</source>
        <translation>Najít botu dotykem v %1 bodech a pak ji kartáčovat tam, kde je: %2 tahů, %3, přítlak %4 N, kartáč běží.</translation>
    </message>
    <message>
        <location filename="../widgets/texts.cpp" line="121" />
        <source>Brush the shoe: %1 strokes, %2, pressing %3 N, the brush running.</source>
        <translation>Kartáčovat botu: počet tahů %1, %2, přítlak %3 N, kartáč běží.</translation>
    </message>
</context>
<context>
    <name>capek::console::ArmView</name>
    <message>
        <location filename="../widgets/arm_view.cpp" line="193" />
        <source>3D view: no OpenGL on this display</source>
        <translation>3D pohled: na tomto displeji není OpenGL</translation>
    </message>
</context>
<context>
    <name>capek::console::BrushPanel</name>
    <message>
        <location filename="../widgets/brush_panel.cpp" line="41" />
        <location filename="../widgets/brush_panel.cpp" line="68" />
        <source>Brush motor</source>
        <translation>Motor kartáče</translation>
    </message>
    <message>
        <location filename="../widgets/brush_panel.cpp" line="41" />
        <source>Start the brush motor?</source>
        <translation>Spustit motor kartáče?</translation>
    </message>
    <message>
        <location filename="../widgets/brush_panel.cpp" line="49" />
        <source>Refused: %1</source>
        <translation>Odmítnuto: %1</translation>
    </message>
    <message>
        <location filename="../widgets/brush_panel.cpp" line="80" />
        <source>Speed from the force spectrum: —</source>
        <translation>Otáčky ze spektra síly: —</translation>
    </message>
    <message>
        <location filename="../widgets/brush_panel.cpp" line="81" />
        <source>Force noise: —</source>
        <translation>Šum síly: —</translation>
    </message>
    <message>
        <location filename="../widgets/brush_panel.cpp" line="92" />
        <source>Speed from the force spectrum: %1 rpm (%2 Hz, %3 N)</source>
        <translation>Otáčky ze spektra síly: %1 ot/min (%2 Hz, %3 N)</translation>
    </message>
    <message>
        <location filename="../widgets/brush_panel.cpp" line="97" />
        <source>Speed from the force spectrum: no brush line</source>
        <translation>Otáčky ze spektra síly: kartáč ve spektru není</translation>
    </message>
    <message>
        <location filename="../widgets/brush_panel.cpp" line="98" />
        <source>Force noise (fx, σ over 2 s): %1 N</source>
        <translation>Šum síly (fx, σ za 2 s): %1 N</translation>
    </message>
    <message>
        <location filename="../widgets/brush_panel.cpp" line="104" />
        <source>Switch brush OFF</source>
        <translation>Vypnout kartáč</translation>
    </message>
    <message>
        <location filename="../widgets/brush_panel.cpp" line="104" />
        <source>Switch brush ON…</source>
        <translation>Zapnout kartáč…</translation>
    </message>
    <message>
        <location filename="../widgets/brush_panel.cpp" line="108" />
        <source>Commanded output: %1</source>
        <translation>Povelový výstup: %1</translation>
    </message>
    <message>
        <location filename="../widgets/brush_panel.cpp" line="108" />
        <location filename="../widgets/brush_panel.cpp" line="109" />
        <source>on</source>
        <translation>zap.</translation>
    </message>
    <message>
        <location filename="../widgets/brush_panel.cpp" line="108" />
        <location filename="../widgets/brush_panel.cpp" line="109" />
        <source>off</source>
        <translation>vyp.</translation>
    </message>
    <message>
        <location filename="../widgets/brush_panel.cpp" line="109" />
        <source>Reported by the robot: %1</source>
        <translation>Hlášeno robotem: %1</translation>
    </message>
    <message>
        <location filename="../widgets/brush_panel.cpp" line="114" />
        <source>stated delay %1 ms</source>
        <translation>udávané zpoždění %1 ms</translation>
    </message>
    <message>
        <location filename="../widgets/brush_panel.cpp" line="116" />
        <source>Notch filter: — (the console's loop is not running)</source>
        <translation>Pásmová zádrž: — (smyčka konzole neběží)</translation>
    </message>
    <message>
        <location filename="../widgets/brush_panel.cpp" line="118" />
        <source>Notch filter: inactive (brush off or notch disabled); centre %1 Hz, %2</source>
        <translation>Pásmová zádrž: neaktivní (kartáč vypnut nebo zádrž zakázána); střed %1 Hz, %2</translation>
    </message>
    <message>
        <location filename="../widgets/brush_panel.cpp" line="122" />
        <source>Notch filter: active at %1 Hz, tracking the brush at %2 Hz (%3 N); %4</source>
        <translation>Pásmová zádrž: aktivní na %1 Hz, sleduje kartáč na %2 Hz (%3 N); %4</translation>
    </message>
    <message>
        <location filename="../widgets/brush_panel.cpp" line="128" />
        <source>Notch filter: active at %1 Hz, brush frequency not tracked yet; %2</source>
        <translation>Pásmová zádrž: aktivní na %1 Hz, frekvence kartáče zatím nesledována; %2</translation>
    </message>
    <message>
        <location filename="../widgets/brush_panel.cpp" line="131" />
        <source>Simulated rotor speed (for comparison): %1 rpm</source>
        <translation>Simulované otáčky rotoru (pro srovnání): %1 ot/min</translation>
    </message>
</context>
<context>
    <name>capek::console::CalibrationWizard</name>
    <message>
        <location filename="../widgets/calibration_wizard.cpp" line="151" />
        <source>Baseline file</source>
        <translation>Soubor referenčního měření</translation>
    </message>
    <message>
        <location filename="../widgets/calibration_wizard.cpp" line="152" />
        <source>Calibration baselines (*.json)</source>
        <translation>Referenční měření kalibrace (*.json)</translation>
    </message>
    <message>
        <location filename="../widgets/calibration_wizard.cpp" line="238" />
        <source>Tool calibration</source>
        <translation>Kalibrace nástroje</translation>
    </message>
    <message>
        <location filename="../widgets/calibration_wizard.cpp" line="239" />
        <source>Start</source>
        <translation>Spustit</translation>
    </message>
    <message>
        <location filename="../widgets/calibration_wizard.cpp" line="241" />
        <source>&lt; Back</source>
        <translation>&lt; Zpět</translation>
    </message>
    <message>
        <location filename="../widgets/calibration_wizard.cpp" line="242" />
        <source>Next &gt;</source>
        <translation>Další &gt;</translation>
    </message>
    <message>
        <location filename="../widgets/calibration_wizard.cpp" line="243" />
        <source>Finish</source>
        <translation>Dokončit</translation>
    </message>
    <message>
        <location filename="../widgets/calibration_wizard.cpp" line="245" />
        <source>Cancel</source>
        <translation>Zrušit</translation>
    </message>
    <message>
        <location filename="../widgets/calibration_wizard.cpp" line="245" />
        <location filename="../widgets/calibration_wizard.cpp" line="392" />
        <location filename="../widgets/calibration_wizard.cpp" line="490" />
        <source>Close</source>
        <translation>Zavřít</translation>
    </message>
    <message>
        <location filename="../widgets/calibration_wizard.cpp" line="246" />
        <source>Calibrate the tool's weight</source>
        <translation>Kalibrace hmotnosti nástroje</translation>
    </message>
    <message>
        <location filename="../widgets/calibration_wizard.cpp" line="247" />
        <source>Mass, centre of mass and wrench offset from the wrench at still poses</source>
        <translation>Hmotnost, těžiště a offset silového vektoru z měření v klidových polohách</translation>
    </message>
    <message>
        <location filename="../widgets/calibration_wizard.cpp" line="248" />
        <source>Poses:</source>
        <translation>Polohy:</translation>
    </message>
    <message>
        <location filename="../widgets/calibration_wizard.cpp" line="249" />
        <source>Brush motor:</source>
        <translation>Motor kartáče:</translation>
    </message>
    <message>
        <location filename="../widgets/calibration_wizard.cpp" line="250" />
        <source>off (the weight only)</source>
        <translation>vypnutý (jen hmotnost)</translation>
    </message>
    <message>
        <location filename="../widgets/calibration_wizard.cpp" line="251" />
        <source>on (needs a baseline)</source>
        <translation>zapnutý (vyžaduje referenční měření)</translation>
    </message>
    <message>
        <location filename="../widgets/calibration_wizard.cpp" line="252" />
        <source>off, then on (the weight and the motor's shift)</source>
        <translation>vypnutý, pak zapnutý (hmotnost i posun od motoru)</translation>
    </message>
    <message>
        <location filename="../widgets/calibration_wizard.cpp" line="253" />
        <source>Baseline (optional):</source>
        <translation>Referenční měření (volitelné):</translation>
    </message>
    <message>
        <location filename="../widgets/calibration_wizard.cpp" line="254" />
        <source>a file from capek calibrate --mount none</source>
        <translation>soubor z capek calibrate --mount none</translation>
    </message>
    <message>
        <location filename="../widgets/calibration_wizard.cpp" line="255" />
        <source>Browse…</source>
        <translation>Procházet…</translation>
    </message>
    <message>
        <location filename="../widgets/calibration_wizard.cpp" line="256" />
        <source>Keep the current tool's flange part; the rest is the brush motor</source>
        <translation>Ponechat přírubu současného nástroje; zbytek je motor kartáče</translation>
    </message>
    <message>
        <location filename="../widgets/calibration_wizard.cpp" line="257" />
        <source>Calibrating</source>
        <translation>Kalibrace probíhá</translation>
    </message>
    <message>
        <location filename="../widgets/calibration_wizard.cpp" line="258" />
        <source>Every move is confirmed first; the estimate appears from the sixth pose</source>
        <translation>Každý pohyb se nejprve potvrzuje; odhad se objeví od šesté polohy</translation>
    </message>
    <message>
        <location filename="../widgets/calibration_wizard.cpp" line="259" />
        <source>Abort (the robot holds)</source>
        <translation>Přerušit (robot zastaví)</translation>
    </message>
    <message>
        <location filename="../widgets/calibration_wizard.cpp" line="261" />
        <source>Pose</source>
        <translation>Poloha</translation>
    </message>
    <message>
        <location filename="../widgets/calibration_wizard.cpp" line="261" />
        <source>Brush</source>
        <translation>Kartáč</translation>
    </message>
    <message>
        <location filename="../widgets/calibration_wizard.cpp" line="261" />
        <source>State</source>
        <translation>Stav</translation>
    </message>
    <message>
        <location filename="../widgets/calibration_wizard.cpp" line="261" />
        <source>Attempts</source>
        <translation>Pokusy</translation>
    </message>
    <message>
        <location filename="../widgets/calibration_wizard.cpp" line="261" />
        <source>Residual force [N]</source>
        <translation>Zbytková síla [N]</translation>
    </message>
    <message>
        <location filename="../widgets/calibration_wizard.cpp" line="261" />
        <source>Residual moment [N·m]</source>
        <translation>Zbytkový moment [N·m]</translation>
    </message>
    <message>
        <location filename="../widgets/calibration_wizard.cpp" line="262" />
        <source>Result</source>
        <translation>Výsledek</translation>
    </message>
    <message>
        <location filename="../widgets/calibration_wizard.cpp" line="263" />
        <source>The calibrated tool beside the tool the controller uses now</source>
        <translation>Kalibrovaný nástroj vedle nástroje, který řízení používá nyní</translation>
    </message>
    <message>
        <location filename="../widgets/calibration_wizard.cpp" line="265" />
        <source>Current: %1</source>
        <translation>Současný: %1</translation>
    </message>
    <message>
        <location filename="../widgets/calibration_wizard.cpp" line="265" />
        <source>Calibrated</source>
        <translation>Kalibrovaný</translation>
    </message>
    <message>
        <location filename="../widgets/calibration_wizard.cpp" line="266" />
        <source>Save tool file…</source>
        <translation>Uložit soubor nástroje…</translation>
    </message>
    <message>
        <location filename="../widgets/calibration_wizard.cpp" line="267" />
        <source>Apply to the controller</source>
        <translation>Použít v řízení</translation>
    </message>
    <message>
        <location filename="../widgets/calibration_wizard.cpp" line="277" />
        <source>&lt;p&gt;The arm moves the tool to &lt;b&gt;%1 orientations&lt;/b&gt; around one point above the shoe stand, waits until it is still and records the wrench at each pose for a second. From these the console finds the tool's mass, centre of mass and the wrench offset, and, with the brush motor running, the motor's switch-on shift. This takes about &lt;b&gt;%2 min&lt;/b&gt;.&lt;/p&gt;&lt;p&gt;&lt;b&gt;The arm moves.&lt;/b&gt; Before every move the target pose is shown in blue in the 3D view and you are asked to confirm. Mount the tool and keep it &lt;b&gt;free&lt;/b&gt;: nothing may touch the tool, the brush or the cable during the recordings (a disturbed recording is repeated).&lt;/p&gt;&lt;p&gt;Abort or Cancel at any step: the robot holds where it is under a latched stop (Acknowledge to continue).&lt;/p&gt;</source>
        <translation>&lt;p&gt;Rameno natočí nástroj do &lt;b&gt;%1 orientací&lt;/b&gt; kolem jednoho bodu nad stojanem boty, počká, až se ustálí, a v každé poloze sekundu zaznamenává silový vektor. Z toho konzole určí hmotnost nástroje, jeho těžiště a offset silového vektoru a při běžícím motoru kartáče i posun po jeho zapnutí. Trvá to asi &lt;b&gt;%2 min&lt;/b&gt;.&lt;/p&gt;&lt;p&gt;&lt;b&gt;Rameno se pohybuje.&lt;/b&gt; Před každým pohybem se cílová poloha zobrazí modře ve 3D pohledu a budete požádáni o potvrzení. Namontujte nástroj a nechte jej &lt;b&gt;volný&lt;/b&gt;: během záznamu se nástroje, kartáče ani kabelu nesmí nic dotýkat (narušený záznam se opakuje).&lt;/p&gt;&lt;p&gt;Přerušit nebo zrušit lze v kterémkoli kroku: robot zůstane stát na místě se zablokovaným zastavením (pokračujte potvrzením).&lt;/p&gt;</translation>
    </message>
    <message>
        <location filename="../widgets/calibration_wizard.cpp" line="328" />
        <source>A stop is latched: acknowledge it first</source>
        <translation>Zastavení je zablokováno: nejprve je potvrďte</translation>
    </message>
    <message>
        <location filename="../widgets/calibration_wizard.cpp" line="329" />
        <source>An experiment is running</source>
        <translation>Probíhá experiment</translation>
    </message>
    <message>
        <location filename="../widgets/calibration_wizard.cpp" line="334" />
        <location filename="../widgets/calibration_wizard.cpp" line="342" />
        <source>Baseline: %1</source>
        <translation>Referenční měření: %1</translation>
    </message>
    <message>
        <location filename="../widgets/calibration_wizard.cpp" line="339" />
        <source>No calibration poses from here: %1</source>
        <translation>Odsud nejsou kalibrační polohy: %1</translation>
    </message>
    <message>
        <location filename="../widgets/calibration_wizard.cpp" line="349" />
        <source>Baseline: %1 poses, apparent mass %2 kg (the arm's model error), subtracted</source>
        <translation>Referenční měření: %1 poloh, zdánlivá hmotnost %2 kg (chyba modelu ramene), odečte se</translation>
    </message>
    <message>
        <location filename="../widgets/calibration_wizard.cpp" line="353" />
        <source>No baseline: the arm's model error (about 1 % of the mass) stays in the result</source>
        <translation>Bez referenčního měření: chyba modelu ramene (asi 1 % hmotnosti) zůstane ve výsledku</translation>
    </message>
    <message>
        <location filename="../widgets/calibration_wizard.cpp" line="373" />
        <location filename="../widgets/calibration_wizard.cpp" line="413" />
        <location filename="../widgets/calibration_wizard.cpp" line="419" />
        <location filename="../widgets/calibration_wizard.cpp" line="452" />
        <location filename="../widgets/calibration_wizard.cpp" line="470" />
        <source>on</source>
        <translation>zap.</translation>
    </message>
    <message>
        <location filename="../widgets/calibration_wizard.cpp" line="373" />
        <location filename="../widgets/calibration_wizard.cpp" line="413" />
        <location filename="../widgets/calibration_wizard.cpp" line="419" />
        <location filename="../widgets/calibration_wizard.cpp" line="452" />
        <location filename="../widgets/calibration_wizard.cpp" line="470" />
        <source>off</source>
        <translation>vyp.</translation>
    </message>
    <message>
        <location filename="../widgets/calibration_wizard.cpp" line="378" />
        <source>Estimate: from the sixth recorded pose</source>
        <translation>Odhad: od šesté zaznamenané polohy</translation>
    </message>
    <message>
        <location filename="../widgets/calibration_wizard.cpp" line="390" />
        <source>Not started: %1</source>
        <translation>Nespuštěno: %1</translation>
    </message>
    <message>
        <location filename="../widgets/calibration_wizard.cpp" line="394" />
        <source>Waiting for the first confirmation</source>
        <translation>Čeká se na první potvrzení</translation>
    </message>
    <message>
        <location filename="../widgets/calibration_wizard.cpp" line="409" />
        <source>awaiting confirmation</source>
        <translation>čeká na potvrzení</translation>
    </message>
    <message>
        <location filename="../widgets/calibration_wizard.cpp" line="410" />
        <source>Pose %1 of %2 (brush %3): confirm the move (the target is shown in blue in the 3D view)</source>
        <translation>Poloha %1 z %2 (kartáč %3): potvrďte pohyb (cíl je modře ve 3D pohledu)</translation>
    </message>
    <message>
        <location filename="../widgets/calibration_wizard.cpp" line="415" />
        <source>Move the arm to calibration pose %1 of %2 (brush %3)? The target is shown in blue in the 3D view; the arm moves with compliance off. Keep clear of it.</source>
        <translation>Přesunout rameno do kalibrační polohy %1 z %2 (kartáč %3)? Cíl je modře ve 3D pohledu; rameno se pohybuje s vypnutou poddajností. Nezdržujte se v jeho dosahu.</translation>
    </message>
    <message>
        <location filename="../widgets/calibration_wizard.cpp" line="420" />
        <source>Calibration: move the arm?</source>
        <translation>Kalibrace: pohnout ramenem?</translation>
    </message>
    <message>
        <location filename="../widgets/calibration_wizard.cpp" line="423" />
        <source>not confirmed</source>
        <translation>nepotvrzeno</translation>
    </message>
    <message>
        <location filename="../widgets/calibration_wizard.cpp" line="430" />
        <source>moving</source>
        <translation>pohyb</translation>
    </message>
    <message>
        <location filename="../widgets/calibration_wizard.cpp" line="431" />
        <source>settling</source>
        <translation>ustalování</translation>
    </message>
    <message>
        <location filename="../widgets/calibration_wizard.cpp" line="432" />
        <source>recording</source>
        <translation>záznam</translation>
    </message>
    <message>
        <location filename="../widgets/calibration_wizard.cpp" line="433" />
        <source>disturbed: repeating</source>
        <translation>narušeno: opakuje se</translation>
    </message>
    <message>
        <location filename="../widgets/calibration_wizard.cpp" line="434" />
        <source>brush spinning up</source>
        <translation>kartáč se roztáčí</translation>
    </message>
    <message>
        <location filename="../widgets/calibration_wizard.cpp" line="449" />
        <source>Pose %1 of %2 (brush %3): %4</source>
        <translation>Poloha %1 z %2 (kartáč %3): %4</translation>
    </message>
    <message>
        <location filename="../widgets/calibration_wizard.cpp" line="457" />
        <source>recorded</source>
        <translation>zaznamenáno</translation>
    </message>
    <message>
        <location filename="../widgets/calibration_wizard.cpp" line="468" />
        <source>Estimate (brush %1, %2 poses): mass %3 kg, centre of mass %4 mm, offset f %5 N, m %6 N·m; condition number %7</source>
        <translation>Odhad (kartáč %1, %2 poloh): hmotnost %3 kg, těžiště %4 mm, offset f %5 N, m %6 N·m; číslo podmíněnosti %7</translation>
    </message>
    <message>
        <location filename="../widgets/calibration_wizard.cpp" line="478" />
        <source>Estimate: from the sixth recorded pose (%1 recorded)</source>
        <translation>Odhad: od šesté zaznamenané polohy (zaznamenáno %1)</translation>
    </message>
    <message>
        <location filename="../widgets/calibration_wizard.cpp" line="499" />
        <source>Completed: %1 recordings, %2 repeated after a disturbance. Next: the result.</source>
        <translation>Dokončeno: %1 záznamů, %2 opakováno po narušení. Dále: výsledek.</translation>
    </message>
    <message>
        <location filename="../widgets/calibration_wizard.cpp" line="514" />
        <source>Not completed: %1. The robot holds where it is; acknowledge the stop to continue.</source>
        <translation>Nedokončeno: %1. Robot stojí na místě; pro pokračování potvrďte zastavení.</translation>
    </message>
    <message>
        <location filename="../widgets/calibration_wizard.cpp" line="528" />
        <source>%1 poses, condition number %2 (refused above %3), largest residual %4 N, %5 recordings repeated; baseline %6.</source>
        <translation>%1 poloh, číslo podmíněnosti %2 (odmítá se nad %3), největší zbytek %4 N, opakováno %5 záznamů; referenční měření %6.</translation>
    </message>
    <message>
        <location filename="../widgets/calibration_wizard.cpp" line="535" />
        <source>subtracted</source>
        <translation>odečteno</translation>
    </message>
    <message>
        <location filename="../widgets/calibration_wizard.cpp" line="535" />
        <source>none (the arm's model error is in the result)</source>
        <translation>žádné (chyba modelu ramene je ve výsledku)</translation>
    </message>
    <message>
        <location filename="../widgets/calibration_wizard.cpp" line="545" />
        <source>total mass [kg]</source>
        <translation>celková hmotnost [kg]</translation>
    </message>
    <message>
        <location filename="../widgets/calibration_wizard.cpp" line="546" />
        <location filename="../widgets/calibration_wizard.cpp" line="557" />
        <source>kg</source>
        <translation>kg</translation>
    </message>
    <message>
        <location filename="../widgets/calibration_wizard.cpp" line="547" />
        <source>centre of mass [mm]</source>
        <translation>těžiště [mm]</translation>
    </message>
    <message>
        <location filename="../widgets/calibration_wizard.cpp" line="548" />
        <location filename="../widgets/calibration_wizard.cpp" line="560" />
        <location filename="../widgets/calibration_wizard.cpp" line="582" />
        <source>mm</source>
        <translation>mm</translation>
    </message>
    <message>
        <location filename="../widgets/calibration_wizard.cpp" line="556" />
        <source>%1: mass [kg]</source>
        <translation>%1: hmotnost [kg]</translation>
    </message>
    <message>
        <location filename="../widgets/calibration_wizard.cpp" line="558" />
        <source>%1: centre of mass [mm]</source>
        <translation>%1: těžiště [mm]</translation>
    </message>
    <message>
        <location filename="../widgets/calibration_wizard.cpp" line="562" />
        <source>wrench offset, force [N]</source>
        <translation>offset, síla [N]</translation>
    </message>
    <message>
        <location filename="../widgets/calibration_wizard.cpp" line="564" />
        <location filename="../widgets/calibration_wizard.cpp" line="574" />
        <source>N</source>
        <translation>N</translation>
    </message>
    <message>
        <location filename="../widgets/calibration_wizard.cpp" line="565" />
        <source>wrench offset, moment [N·m]</source>
        <translation>offset, moment [N·m]</translation>
    </message>
    <message>
        <location filename="../widgets/calibration_wizard.cpp" line="568" />
        <source>N·m</source>
        <translation>N·m</translation>
    </message>
    <message>
        <location filename="../widgets/calibration_wizard.cpp" line="569" />
        <source>brush-on offset, force [N]</source>
        <translation>offset při zapnutém kartáči, síla [N]</translation>
    </message>
    <message>
        <location filename="../widgets/calibration_wizard.cpp" line="570" />
        <source>not measured (kept)</source>
        <translation>neměřeno (ponecháno)</translation>
    </message>
    <message>
        <location filename="../widgets/calibration_wizard.cpp" line="585" />
        <source>Changed by %1 (it matters from %2 %3): check the tool before applying it</source>
        <translation>Změna o %1 (podstatná od %2 %3): před použitím nástroj zkontrolujte</translation>
    </message>
    <message>
        <location filename="../widgets/calibration_wizard.cpp" line="587" />
        <source>%1 by %2</source>
        <translation>%1 o %2</translation>
    </message>
    <message>
        <location filename="../widgets/calibration_wizard.cpp" line="594" />
        <source>No difference that matters against the current tool file (mass within %1 kg, centre of mass within %2 mm, offsets within %3 N and %4 N·m).</source>
        <translation>Proti současnému souboru nástroje žádný podstatný rozdíl (hmotnost do %1 kg, těžiště do %2 mm, offsety do %3 N a %4 N·m).</translation>
    </message>
    <message>
        <location filename="../widgets/calibration_wizard.cpp" line="598" />
        <source>Differences that matter (highlighted): %1. Check the tool's mounting before applying it.</source>
        <translation>Podstatné rozdíly (zvýrazněné): %1. Před použitím zkontrolujte upevnění nástroje.</translation>
    </message>
    <message>
        <location filename="../widgets/calibration_wizard.cpp" line="625" />
        <location filename="../widgets/calibration_wizard.cpp" line="664" />
        <source>no calibrated tool</source>
        <translation>žádný kalibrovaný nástroj</translation>
    </message>
    <message>
        <location filename="../widgets/calibration_wizard.cpp" line="632" />
        <source>%1: cannot be written</source>
        <translation>%1: nelze zapsat</translation>
    </message>
    <message>
        <location filename="../widgets/calibration_wizard.cpp" line="643" />
        <source>%1 saved, but the report %2 cannot be written</source>
        <translation>%1 uložen, ale zprávu %2 nelze zapsat</translation>
    </message>
    <message>
        <location filename="../widgets/calibration_wizard.cpp" line="647" />
        <source>Saved the tool file to %1 and the report to %2</source>
        <translation>Soubor nástroje uložen do %1 a zpráva do %2</translation>
    </message>
    <message>
        <location filename="../widgets/calibration_wizard.cpp" line="655" />
        <source>Save the tool file</source>
        <translation>Uložit soubor nástroje</translation>
    </message>
    <message>
        <location filename="../widgets/calibration_wizard.cpp" line="656" />
        <source>Tool files (*.yaml)</source>
        <translation>Soubory nástrojů (*.yaml)</translation>
    </message>
    <message>
        <location filename="../widgets/calibration_wizard.cpp" line="668" />
        <source>Applied: the controller compensates the calibrated tool (%1 kg) from its next cycle</source>
        <translation>Použito: řízení kompenzuje kalibrovaný nástroj (%1 kg) od příštího cyklu</translation>
    </message>
    <message>
        <location filename="../widgets/calibration_wizard.cpp" line="676" />
        <source>Apply the calibrated tool?</source>
        <translation>Použít kalibrovaný nástroj?</translation>
    </message>
    <message>
        <location filename="../widgets/calibration_wizard.cpp" line="677" />
        <source>Apply the calibrated tool (%1 kg) to the controller? The compensated force changes at once; with compliance on the arm may move by the difference.</source>
        <translation>Použít kalibrovaný nástroj (%1 kg) v řízení? Kompenzovaná síla se změní okamžitě; se zapnutou poddajností se rameno může o rozdíl pohnout.</translation>
    </message>
    <message>
        <location filename="../widgets/calibration_wizard.cpp" line="682" />
        <source>Not applied: %1</source>
        <translation>Nepoužito: %1</translation>
    </message>
</context>
<context>
    <name>capek::console::CheckDialog</name>
    <message>
        <location filename="../widgets/check_dialog.cpp" line="96" />
        <source>Folder for the check reports</source>
        <translation>Složka pro zprávy z kontrol</translation>
    </message>
    <message>
        <location filename="../widgets/check_dialog.cpp" line="123" />
        <source>Choose a folder for the report.</source>
        <translation>Vyberte složku pro zprávu.</translation>
    </message>
    <message>
        <location filename="../widgets/check_dialog.cpp" line="126" />
        <source>Not started: %1</source>
        <translation>Nespuštěno: %1</translation>
    </message>
    <message>
        <location filename="../widgets/check_dialog.cpp" line="135" />
        <source>Checking… the robot is answered with its own position; nothing moves.</source>
        <translation>Kontroluje se… robotu se odpovídá jeho vlastní polohou; nic se nepohne.</translation>
    </message>
    <message>
        <location filename="../widgets/check_dialog.cpp" line="155" />
        <source>Check connection</source>
        <translation>Kontrola spojení</translation>
    </message>
    <message>
        <location filename="../widgets/check_dialog.cpp" line="156" />
        <source>A monitor-only session before anything moves: the console answers the robot with its own position and never commands motion, then judges the period, the connection's quality and latency, the robot's state and modes, the joints' margins, the payload against the tool file, the e-stops and I/O, and the controller's clock.</source>
        <translation>Relace jen pro sledování, než se cokoli pohne: konzole odpovídá robotu jeho vlastní polohou a nikdy nepřikazuje pohyb; pak posoudí periodu, kvalitu a zpoždění spojení, stav a režimy robota, rezervy kloubů, zátěž proti souboru nástroje, nouzová zastavení a I/O a hodiny řídicí jednotky.</translation>
    </message>
    <message>
        <location filename="../widgets/check_dialog.cpp" line="160" />
        <source>Duration</source>
        <translation>Doba trvání</translation>
    </message>
    <message>
        <location filename="../widgets/check_dialog.cpp" line="161" />
        <source>Report folder</source>
        <translation>Složka pro zprávu</translation>
    </message>
    <message>
        <location filename="../widgets/check_dialog.cpp" line="162" />
        <source>Choose…</source>
        <translation>Vybrat…</translation>
    </message>
    <message>
        <location filename="../widgets/check_dialog.cpp" line="163" />
        <source>Start check</source>
        <translation>Spustit kontrolu</translation>
    </message>
    <message>
        <location filename="../widgets/check_dialog.cpp" line="164" />
        <source>Close</source>
        <translation>Zavřít</translation>
    </message>
    <message>
        <location filename="../widgets/check_dialog.cpp" line="165" />
        <source>Finding</source>
        <translation>Zjištění</translation>
    </message>
    <message>
        <location filename="../widgets/check_dialog.cpp" line="165" />
        <source>Verdict</source>
        <translation>Výsledek</translation>
    </message>
    <message>
        <location filename="../widgets/check_dialog.cpp" line="165" />
        <source>Figure</source>
        <translation>Hodnota</translation>
    </message>
    <message>
        <location filename="../widgets/check_dialog.cpp" line="176" />
        <source>The check runs over FRI only: start the console with --robot HOST[:PORT].</source>
        <translation>Kontrola běží jen přes FRI: spusťte konzoli s --robot HOST[:PORT].</translation>
    </message>
    <message>
        <location filename="../widgets/check_dialog.cpp" line="178" />
        <source>Waiting for the robot's FRI session…</source>
        <translation>Čeká se na relaci FRI robota…</translation>
    </message>
    <message>
        <location filename="../widgets/check_dialog.cpp" line="182" />
        <source>Connection</source>
        <translation>Spojení</translation>
    </message>
    <message>
        <location filename="../widgets/check_dialog.cpp" line="183" />
        <source>Period and receive multiplier</source>
        <translation>Perioda a násobitel příjmu</translation>
    </message>
    <message>
        <location filename="../widgets/check_dialog.cpp" line="184" />
        <source>Connection quality</source>
        <translation>Kvalita spojení</translation>
    </message>
    <message>
        <location filename="../widgets/check_dialog.cpp" line="185" />
        <source>Reply latency and missed periods</source>
        <translation>Zpoždění odpovědí a vynechané periody</translation>
    </message>
    <message>
        <location filename="../widgets/check_dialog.cpp" line="186" />
        <source>Session and motion</source>
        <translation>Relace a pohyb</translation>
    </message>
    <message>
        <location filename="../widgets/check_dialog.cpp" line="187" />
        <source>Safety state</source>
        <translation>Stav bezpečnosti</translation>
    </message>
    <message>
        <location filename="../widgets/check_dialog.cpp" line="188" />
        <source>Operation mode</source>
        <translation>Provozní režim</translation>
    </message>
    <message>
        <location filename="../widgets/check_dialog.cpp" line="189" />
        <source>Drives</source>
        <translation>Pohony</translation>
    </message>
    <message>
        <location filename="../widgets/check_dialog.cpp" line="190" />
        <source>Control mode</source>
        <translation>Režim řízení</translation>
    </message>
    <message>
        <location filename="../widgets/check_dialog.cpp" line="191" />
        <source>Joints and limit margins</source>
        <translation>Klouby a rezervy k mezím</translation>
    </message>
    <message>
        <location filename="../widgets/check_dialog.cpp" line="192" />
        <source>Payload (τ_ext at rest against the tool file)</source>
        <translation>Zátěž (τ_ext v klidu proti souboru nástroje)</translation>
    </message>
    <message>
        <location filename="../widgets/check_dialog.cpp" line="193" />
        <source>E-stop circuits</source>
        <translation>Obvody nouzového zastavení</translation>
    </message>
    <message>
        <location filename="../widgets/check_dialog.cpp" line="194" />
        <source>I/O box signals</source>
        <translation>Signály I/O boxu</translation>
    </message>
    <message>
        <location filename="../widgets/check_dialog.cpp" line="195" />
        <source>Clock and timestamp regularity</source>
        <translation>Hodiny a pravidelnost časových značek</translation>
    </message>
    <message>
        <location filename="../widgets/check_dialog.cpp" line="207" />
        <source>pass</source>
        <translation>vyhovuje</translation>
    </message>
    <message>
        <location filename="../widgets/check_dialog.cpp" line="208" />
        <source>warn</source>
        <translation>varování</translation>
    </message>
    <message>
        <location filename="../widgets/check_dialog.cpp" line="209" />
        <source>fail</source>
        <translation>nevyhovuje</translation>
    </message>
    <message>
        <location filename="../widgets/check_dialog.cpp" line="228" />
        <source>PASS</source>
        <translation>VYHOVUJE</translation>
    </message>
    <message>
        <location filename="../widgets/check_dialog.cpp" line="229" />
        <source>WARN</source>
        <translation>VAROVÁNÍ</translation>
    </message>
    <message>
        <location filename="../widgets/check_dialog.cpp" line="230" />
        <source>FAIL</source>
        <translation>NEVYHOVUJE</translation>
    </message>
    <message>
        <location filename="../widgets/check_dialog.cpp" line="231" />
        <source>Result: %1. Report: %2</source>
        <translation>Výsledek: %1. Zpráva: %2</translation>
    </message>
    <message>
        <location filename="../widgets/check_dialog.cpp" line="232" />
        <source>Result: %1. The report could not be written: %2</source>
        <translation>Výsledek: %1. Zprávu nelze zapsat: %2</translation>
    </message>
</context>
<context>
    <name>capek::console::CleanPanel</name>
    <message>
        <location filename="../widgets/clean_panel.cpp" line="72" />
        <source>N, last %1 s</source>
        <translation>N, posledních %1 s</translation>
    </message>
    <message>
        <location filename="../widgets/clean_panel.cpp" line="276" />
        <source>Open a shoe file</source>
        <translation>Otevřít soubor boty</translation>
    </message>
    <message>
        <location filename="../widgets/clean_panel.cpp" line="277" />
        <source>Shoe files (*.yaml *.yml);;All files (*)</source>
        <translation>Soubory bot (*.yaml *.yml);;Všechny soubory (*)</translation>
    </message>
    <message>
        <location filename="../widgets/clean_panel.cpp" line="321" />
        <source>Cannot use %1:
%2</source>
        <translation>%1 nelze použít:
%2</translation>
    </message>
    <message>
        <location filename="../widgets/clean_panel.cpp" line="407" />
        <source>%1 strokes, %2 (estimated), on %3</source>
        <translation>Počet tahů %1, %2 (odhad), bota %3</translation>
    </message>
    <message>
        <location filename="../widgets/clean_panel.cpp" line="411" />
        <source>Planned where the touches found the shoe.</source>
        <translation>Naplánováno tam, kde dotyky botu našly.</translation>
    </message>
    <message>
        <location filename="../widgets/clean_panel.cpp" line="413" />
        <source>First %1 touches find where the shoe really is; the strokes are then planned there.</source>
        <translation>Nejprve %1 dotyků zjistí, kde bota skutečně je; tahy se pak naplánují tam.</translation>
    </message>
    <message>
        <location filename="../widgets/clean_panel.cpp" line="416" />
        <source>The shoe is set down where it is shown in blue when the run starts.</source>
        <translation>Po spuštění se bota postaví tam, kde je zobrazena modře.</translation>
    </message>
    <message>
        <location filename="../widgets/clean_panel.cpp" line="421" />
        <source>%1. %2 (%3, %4 s)</source>
        <translation>%1. %2 (%3, %4 s)</translation>
    </message>
    <message>
        <location filename="../widgets/clean_panel.cpp" line="446" />
        <source>Running…</source>
        <translation>Běží…</translation>
    </message>
    <message>
        <location filename="../widgets/clean_panel.cpp" line="470" />
        <source>Resume the cleaning?</source>
        <translation>Pokračovat v čištění?</translation>
    </message>
    <message>
        <location filename="../widgets/clean_panel.cpp" line="470" />
        <source>Clean the shoe?</source>
        <translation>Vyčistit botu?</translation>
    </message>
    <message>
        <location filename="../widgets/clean_panel.cpp" line="486" />
        <source>Refused: %1</source>
        <translation>Odmítnuto: %1</translation>
    </message>
    <message>
        <location filename="../widgets/clean_panel.cpp" line="492" />
        <source>Completed: %1 of %2 strokes brushed.</source>
        <translation>Dokončeno: vykartáčováno %1 z %2 tahů.</translation>
    </message>
    <message>
        <location filename="../widgets/clean_panel.cpp" line="494" />
        <source>Aborted in stroke %1 of %2: %3</source>
        <translation>Přerušeno v tahu %1 z %2: %3</translation>
    </message>
    <message>
        <location filename="../widgets/clean_panel.cpp" line="496" />
        <source>Not completed (stroke %1 of %2): %3</source>
        <translation>Nedokončeno (tah %1 z %2): %3</translation>
    </message>
    <message>
        <location filename="../widgets/clean_panel.cpp" line="497" />
        <source>Resumed after a stop: %1×</source>
        <translation>Pokračování po zastavení: %1×</translation>
    </message>
    <message>
        <location filename="../widgets/clean_panel.cpp" line="499" />
        <source>Shoe found %1, %2, %3 mm and %4° from where expected (fit %5 mm RMS); the strokes planned there.</source>
        <translation>Bota nalezena %1, %2, %3 mm a %4° od očekávané polohy (shoda %5 mm RMS); tahy naplánovány tam.</translation>
    </message>
    <message>
        <location filename="../widgets/clean_panel.cpp" line="502" />
        <source>Normal-force RMS error: %1 N (target ≤ 1 N)</source>
        <translation>RMS chyba normálové síly: %1 N (cíl ≤ 1 N)</translation>
    </message>
    <message>
        <location filename="../widgets/clean_panel.cpp" line="503" />
        <source>Largest contact force: %1 N</source>
        <translation>Největší kontaktní síla: %1 N</translation>
    </message>
    <message>
        <location filename="../widgets/clean_panel.cpp" line="504" />
        <source>Upper brushed: %1 % (target ≥ 95 %)</source>
        <translation>Vykartáčovaný svršek: %1 % (cíl ≥ 95 %)</translation>
    </message>
    <message>
        <location filename="../widgets/clean_panel.cpp" line="505" />
        <source>Duration: %1 s (estimated %2 s)</source>
        <translation>Doba: %1 s (odhad %2 s)</translation>
    </message>
    <message>
        <location filename="../widgets/clean_panel.cpp" line="506" />
        <source>Forces from the physics (the simulated contact force).</source>
        <translation>Síly z fyziky (simulovaná kontaktní síla).</translation>
    </message>
    <message>
        <location filename="../widgets/clean_panel.cpp" line="507" />
        <source>Forces from the controller's estimate (its wrench along the planned normal).</source>
        <translation>Síly z odhadu regulátoru (jeho síla podél plánované normály).</translation>
    </message>
    <message>
        <location filename="../widgets/clean_panel.cpp" line="508" />
        <source>Files in %1: %2</source>
        <translation>Soubory v %1: %2</translation>
    </message>
    <message>
        <location filename="../widgets/clean_panel.cpp" line="509" />
        <source>Figures: %1</source>
        <translation>Obrázky: %1</translation>
    </message>
    <message>
        <location filename="../widgets/clean_panel.cpp" line="544" />
        <location filename="../widgets/clean_panel.cpp" line="545" />
        <source>Shoe</source>
        <translation>Bota</translation>
    </message>
    <message>
        <location filename="../widgets/clean_panel.cpp" line="548" />
        <source>built-in (%1)</source>
        <translation>vestavěná (%1)</translation>
    </message>
    <message>
        <location filename="../widgets/clean_panel.cpp" line="549" />
        <source>%1 (%2)</source>
        <translation>%1 (%2)</translation>
    </message>
    <message>
        <location filename="../widgets/clean_panel.cpp" line="551" />
        <source>Built-in</source>
        <translation>Vestavěná</translation>
    </message>
    <message>
        <location filename="../widgets/clean_panel.cpp" line="552" />
        <source>Open…</source>
        <translation>Otevřít…</translation>
    </message>
    <message>
        <location filename="../widgets/clean_panel.cpp" line="553" />
        <source>Brushing</source>
        <translation>Kartáčování</translation>
    </message>
    <message>
        <location filename="../widgets/clean_panel.cpp" line="554" />
        <source>Force [N]</source>
        <translation>Síla [N]</translation>
    </message>
    <message>
        <location filename="../widgets/clean_panel.cpp" line="555" />
        <source>Limit [N]</source>
        <translation>Limit [N]</translation>
    </message>
    <message>
        <location filename="../widgets/clean_panel.cpp" line="556" />
        <source>Speed [mm/s]</source>
        <translation>Rychlost [mm/s]</translation>
    </message>
    <message>
        <location filename="../widgets/clean_panel.cpp" line="557" />
        <source>Spacing [mm]</source>
        <translation>Rozteč [mm]</translation>
    </message>
    <message>
        <location filename="../widgets/clean_panel.cpp" line="558" />
        <source>The normal force the brush presses with, 1–30 N</source>
        <translation>Normálová síla, kterou kartáč tlačí, 1–30 N</translation>
    </message>
    <message>
        <location filename="../widgets/clean_panel.cpp" line="559" />
        <source>Above this force the arm stops (latched)</source>
        <translation>Nad touto silou se rameno zastaví (s blokováním)</translation>
    </message>
    <message>
        <location filename="../widgets/clean_panel.cpp" line="560" />
        <source>The roller's speed along a stroke</source>
        <translation>Rychlost válce podél tahu</translation>
    </message>
    <message>
        <location filename="../widgets/clean_panel.cpp" line="561" />
        <source>The distance between neighbouring strokes</source>
        <translation>Vzdálenost sousedních tahů</translation>
    </message>
    <message>
        <location filename="../widgets/clean_panel.cpp" line="562" />
        <source>Shoe shift (simulated cell)</source>
        <translation>Posun boty (simulovaná buňka)</translation>
    </message>
    <message>
        <location filename="../widgets/clean_panel.cpp" line="563" />
        <source>dx [mm]</source>
        <translation>dx [mm]</translation>
    </message>
    <message>
        <location filename="../widgets/clean_panel.cpp" line="564" />
        <source>dy [mm]</source>
        <translation>dy [mm]</translation>
    </message>
    <message>
        <location filename="../widgets/clean_panel.cpp" line="565" />
        <source>dz [mm]</source>
        <translation>dz [mm]</translation>
    </message>
    <message>
        <location filename="../widgets/clean_panel.cpp" line="566" />
        <source>yaw [°]</source>
        <translation>natočení [°]</translation>
    </message>
    <message>
        <location filename="../widgets/clean_panel.cpp" line="570" />
        <source>Only with the embedded simulated cell: on the robot the shoe is where it stands.</source>
        <translation>Jen u vestavěné simulované buňky: u robotu stojí bota tam, kde stojí.</translation>
    </message>
    <message>
        <location filename="../widgets/clean_panel.cpp" line="571" />
        <source>Clean the shoe</source>
        <translation>Vyčistit botu</translation>
    </message>
    <message>
        <location filename="../widgets/clean_panel.cpp" line="572" />
        <source>Output folder</source>
        <translation>Výstupní složka</translation>
    </message>
    <message>
        <location filename="../widgets/clean_panel.cpp" line="573" />
        <source>Preview</source>
        <translation>Náhled</translation>
    </message>
    <message>
        <location filename="../widgets/clean_panel.cpp" line="574" />
        <source>Plan the strokes and show them in the 3D view; nothing moves</source>
        <translation>Naplánuje tahy a ukáže je ve 3D pohledu; nic se nepohne</translation>
    </message>
    <message>
        <location filename="../widgets/clean_panel.cpp" line="575" />
        <source>Run…</source>
        <translation>Spustit…</translation>
    </message>
    <message>
        <location filename="../widgets/clean_panel.cpp" line="576" />
        <source>Abort</source>
        <translation>Přerušit</translation>
    </message>
    <message>
        <location filename="../widgets/clean_panel.cpp" line="577" />
        <source>Overall</source>
        <translation>Celkem</translation>
    </message>
    <message>
        <location filename="../widgets/clean_panel.cpp" line="579" />
        <source>The plan cannot be made: %1</source>
        <translation>Plán nelze sestavit: %1</translation>
    </message>
    <message>
        <location filename="../widgets/clean_panel.cpp" line="583" />
        <source>Preview plans the strokes (nothing moves).</source>
        <translation>Náhled naplánuje tahy (nic se nepohne).</translation>
    </message>
    <message>
        <location filename="../widgets/clean_panel.cpp" line="598" />
        <source>Acknowledge the stop first</source>
        <translation>Nejprve potvrďte zastavení</translation>
    </message>
    <message>
        <location filename="../widgets/clean_panel.cpp" line="612" />
        <source>Finding the shoe: touch %1 of %2 (the brush still)</source>
        <translation>Hledání boty: dotyk %1 z %2 (kartáč stojí)</translation>
    </message>
    <message>
        <location filename="../widgets/clean_panel.cpp" line="616" />
        <source>Waiting for confirmation</source>
        <translation>Čeká na potvrzení</translation>
    </message>
    <message>
        <location filename="../widgets/clean_panel.cpp" line="621" />
        <source>Stroke %1 of %2: %3</source>
        <translation>Tah %1 z %2: %3</translation>
    </message>
    <message>
        <location filename="../widgets/clean_panel.cpp" line="613" />
        <location filename="../widgets/clean_panel.cpp" line="622" />
        <source>Stopped: acknowledge to be asked whether to resume from it</source>
        <translation>Zastaveno: po potvrzení zastavení přijde dotaz, zda od něj pokračovat</translation>
    </message>
    <message>
        <location filename="../widgets/clean_panel.cpp" line="568" />
        <source>Where the shoe really stands against where the plan expects it: the plan does not know the shift; the touches find the shoe and the force its surface.</source>
        <translation>Kde bota skutečně stojí oproti tomu, kde ji čeká plán: plán posun nezná; botu najdou dotyky a její povrch síla.</translation>
    </message>
    <message>
        <location filename="../widgets/clean_panel.cpp" line="626" />
        <location filename="../widgets/clean_panel.cpp" line="628" />
        <source>%1 %</source>
        <translation>%1 %</translation>
    </message>
    <message>
        <location filename="../widgets/clean_panel.cpp" line="630" />
        <source>Normal force: %1 N (reference %2 N; %3)</source>
        <translation>Normálová síla: %1 N (požadovaná %2 N; %3)</translation>
    </message>
    <message>
        <location filename="../widgets/clean_panel.cpp" line="633" />
        <source>the simulated contact force</source>
        <translation>simulovaná kontaktní síla</translation>
    </message>
    <message>
        <location filename="../widgets/clean_panel.cpp" line="633" />
        <source>the controller's estimate</source>
        <translation>odhad regulátoru</translation>
    </message>
    <message>
        <location filename="../widgets/clean_panel.cpp" line="642" />
        <source>Coverage: %1 % of the upper (%2 of %3 cells brushed; green in the 3D view)</source>
        <translation>Pokrytí: %1 % svršku (vykartáčováno %2 z %3 buněk; zeleně ve 3D pohledu)</translation>
    </message>
</context>
<context>
    <name>capek::console::Confirmation</name>
    <message>
        <location filename="../widgets/confirmation.cpp" line="44" />
        <source>&amp;Yes</source>
        <translation>&amp;Ano</translation>
    </message>
    <message>
        <location filename="../widgets/confirmation.cpp" line="45" />
        <source>&amp;No</source>
        <translation>&amp;Ne</translation>
    </message>
</context>
<context>
    <name>capek::console::ControllerFacade</name>
    <message>
        <location filename="../widgets/controller_facade.cpp" line="67" />
        <source>unknown pose '%1'</source>
        <translation>neznámá poloha '%1'</translation>
    </message>
    <message>
        <location filename="../widgets/controller_facade.cpp" line="72" />
        <source>no built-in tool for the cell's mount</source>
        <translation>pro nástroj buňky není vestavěný popis</translation>
    </message>
    <message>
        <location filename="../widgets/controller_facade.cpp" line="156" />
        <source>period_s: must be the link's period, %1 s</source>
        <translation>period_s: musí být perioda spojení, %1 s</translation>
    </message>
    <message>
        <location filename="../widgets/controller_facade.cpp" line="161" />
        <source>an experiment, a calibration or a cleaning is running: apply the settings after it</source>
        <translation>probíhá experiment, kalibrace nebo čištění: nastavení použijte až po něm</translation>
    </message>
    <message>
        <location filename="../widgets/controller_facade.cpp" line="219" />
        <source>no session with the robot: waiting for it</source>
        <translation>žádná relace s robotem: čeká se na ni</translation>
    </message>
    <message>
        <location filename="../widgets/controller_facade.cpp" line="220" />
        <source>the robot's session is refused: %1</source>
        <translation>relace robotu je odmítnuta: %1</translation>
    </message>
    <message>
        <location filename="../widgets/controller_facade.cpp" line="236" />
        <location filename="../widgets/controller_facade.cpp" line="245" />
        <location filename="../widgets/controller_facade_cleaning.cpp" line="67" />
        <source>the robot is stopped: acknowledge the stop first</source>
        <translation>robot stojí: nejprve potvrďte zastavení</translation>
    </message>
    <message>
        <location filename="../widgets/controller_facade.cpp" line="249" />
        <source>an experiment is running</source>
        <translation>běží experiment</translation>
    </message>
    <message>
        <location filename="../widgets/controller_facade.cpp" line="253" />
        <source>a calibration is running</source>
        <translation>probíhá kalibrace</translation>
    </message>
    <message>
        <location filename="../widgets/controller_facade.cpp" line="257" />
        <source>a cleaning is running</source>
        <translation>probíhá čištění</translation>
    </message>
    <message>
        <location filename="../widgets/controller_facade.cpp" line="261" />
        <source>the connection check is running</source>
        <translation>probíhá kontrola spojení</translation>
    </message>
    <message>
        <location filename="../widgets/controller_facade.cpp" line="265" />
        <source>the target is outside the joint limits</source>
        <translation>cíl je mimo limity kloubů</translation>
    </message>
    <message>
        <location filename="../widgets/controller_facade.cpp" line="480" />
        <source>the connection check runs over FRI only (start the console with --robot)</source>
        <translation>kontrola spojení běží jen přes FRI (spusťte konzoli s --robot)</translation>
    </message>
    <message>
        <location filename="../widgets/controller_facade.cpp" line="481" />
        <source>an experiment, a calibration, a cleaning or a check is running</source>
        <translation>probíhá experiment, kalibrace, čištění nebo kontrola</translation>
    </message>
    <message>
        <location filename="../widgets/controller_facade.cpp" line="484" />
        <source>the robot is moving: start the check once it holds</source>
        <translation>robot se pohybuje: kontrolu spusťte, až bude stát</translation>
    </message>
    <message>
        <location filename="../widgets/controller_facade.cpp" line="485" />
        <source>the duration must be 0.5–3600 s</source>
        <translation>doba trvání musí být 0,5–3600 s</translation>
    </message>
    <message>
        <location filename="../widgets/controller_facade.cpp" line="486" />
        <source>no folder for the report</source>
        <translation>chybí složka pro zprávu</translation>
    </message>
    <message>
        <location filename="../widgets/controller_facade.cpp" line="487" />
        <source>cannot make the folder %1</source>
        <translation>složku %1 nelze vytvořit</translation>
    </message>
    <message>
        <location filename="../widgets/controller_facade_activities.cpp" line="18" />
        <location filename="../widgets/controller_facade_activities.cpp" line="155" />
        <location filename="../widgets/controller_facade_cleaning.cpp" line="66" />
        <source>an experiment, a calibration or a cleaning is already running</source>
        <translation>již probíhá experiment, kalibrace nebo čištění</translation>
    </message>
    <message>
        <location filename="../widgets/controller_facade_activities.cpp" line="23" />
        <source>unknown experiment '%1'</source>
        <translation>neznámý experiment '%1'</translation>
    </message>
    <message>
        <location filename="../widgets/controller_facade_activities.cpp" line="127" />
        <source>an experiment, a calibration or a cleaning is running</source>
        <translation>probíhá experiment, kalibrace nebo čištění</translation>
    </message>
    <message>
        <location filename="../widgets/result_text.cpp" line="15" />
        <source>Refused: %1</source>
        <translation>Odmítnuto: %1</translation>
    </message>
    <message>
        <location filename="../widgets/result_text.cpp" line="17" />
        <source>Completed.</source>
        <translation>Dokončeno.</translation>
    </message>
    <message>
        <location filename="../widgets/result_text.cpp" line="18" />
        <source>Aborted: %1</source>
        <translation>Přerušeno: %1</translation>
    </message>
    <message>
        <location filename="../widgets/result_text.cpp" line="21" />
        <source>%1 samples, %2 drops</source>
        <translation>%1 vzorků, %2 ztracených</translation>
    </message>
    <message>
        <location filename="../widgets/controller_facade_cleaning.cpp" line="44" />
        <source>the shoe has no surface to brush</source>
        <translation>bota nemá povrch ke kartáčování</translation>
    </message>
    <message>
        <location filename="../widgets/controller_facade_cleaning.cpp" line="61" />
        <source>the shoe's shift is the simulated cell's: on the robot the shoe is where it stands</source>
        <translation>posun boty patří simulované buňce: u robotu stojí bota tam, kde stojí</translation>
    </message>
    <message>
        <location filename="../widgets/controller_facade_cleaning.cpp" line="63" />
        <source>%1 is a scanned mesh: the simulated cell builds shoes from primitives only; brush it on the robot</source>
        <translation>%1 je naskenovaná síť: simulovaná buňka staví boty jen z primitiv; kartáčujte ji na robotu</translation>
    </message>
    <message>
        <location filename="../widgets/controller_facade_cleaning.cpp" line="76" />
        <source>the plan cannot be made: %1</source>
        <translation>plán nelze sestavit: %1</translation>
    </message>
</context>
<context>
    <name>capek::console::ExperimentForm</name>
    <message>
        <location filename="../widgets/experiment_form.cpp" line="108" />
        <source>unknown experiment</source>
        <translation>neznámý experiment</translation>
    </message>
</context>
<context>
    <name>capek::console::ExperimentsPanel</name>
    <message>
        <location filename="../widgets/experiments_panel.cpp" line="159" />
        <source>unknown pose %1</source>
        <translation>neznámá poloha %1</translation>
    </message>
    <message>
        <location filename="../widgets/experiments_panel.cpp" line="162" />
        <source>Move the robot</source>
        <translation>Pohyb robotu</translation>
    </message>
    <message>
        <location filename="../widgets/experiments_panel.cpp" line="162" />
        <source>Move the arm to %1 now?</source>
        <translation>Přesunout rameno nyní do %1?</translation>
    </message>
    <message>
        <location filename="../widgets/experiments_panel.cpp" line="184" />
        <source>Running…</source>
        <translation>Běží…</translation>
    </message>
    <message>
        <location filename="../widgets/experiments_panel.cpp" line="201" />
        <source>Motion</source>
        <translation>Pohyb</translation>
    </message>
    <message>
        <location filename="../widgets/experiments_panel.cpp" line="202" />
        <source>Pose</source>
        <translation>Poloha</translation>
    </message>
    <message>
        <location filename="../widgets/experiments_panel.cpp" line="203" />
        <source>Move…</source>
        <translation>Přesunout…</translation>
    </message>
    <message>
        <location filename="../widgets/experiments_panel.cpp" line="178" />
        <source>Run an experiment</source>
        <translation>Spustit experiment</translation>
    </message>
    <message>
        <location filename="../widgets/experiments_panel.cpp" line="178" />
        <source>Start?</source>
        <translation>Spustit?</translation>
    </message>
    <message>
        <location filename="../widgets/experiments_panel.cpp" line="204" />
        <source>Calibrate tool…</source>
        <translation>Kalibrovat nástroj…</translation>
    </message>
    <message>
        <location filename="../widgets/experiments_panel.cpp" line="205" />
        <source>Experiments (thesis chapter 9)</source>
        <translation>Experimenty (kapitola 9 práce)</translation>
    </message>
    <message>
        <location filename="../widgets/experiments_panel.cpp" line="206" />
        <source>Experiment</source>
        <translation>Experiment</translation>
    </message>
    <message>
        <location filename="../widgets/experiments_panel.cpp" line="207" />
        <source>Output folder</source>
        <translation>Výstupní složka</translation>
    </message>
    <message>
        <location filename="../widgets/experiments_panel.cpp" line="208" />
        <source>Run…</source>
        <translation>Spustit…</translation>
    </message>
    <message>
        <location filename="../widgets/experiments_panel.cpp" line="209" />
        <source>Abort</source>
        <translation>Přerušit</translation>
    </message>
    <message>
        <location filename="../widgets/experiments_panel.cpp" line="210" />
        <source>Open output folder</source>
        <translation>Otevřít výstupní složku</translation>
    </message>
    <message>
        <location filename="../widgets/experiments_panel.cpp" line="231" />
        <source>%1 %</source>
        <translation>%1 %</translation>
    </message>
    <message>
        <location filename="../widgets/experiments_panel.cpp" line="234" />
        <source>waiting for confirmation</source>
        <translation>čeká na potvrzení</translation>
    </message>
    <message>
        <location filename="../widgets/experiments_panel.cpp" line="234" />
        <source>Phase: %1</source>
        <translation>Fáze: %1</translation>
    </message>
    <message>
        <location filename="../widgets/experiments_panel.cpp" line="236" />
        <source>Fix the marked parameter first</source>
        <translation>Nejprve opravte označený parametr</translation>
    </message>
    <message>
        <location filename="../widgets/experiments_panel.cpp" line="237" />
        <location filename="../widgets/experiments_panel.cpp" line="240" />
        <source>Acknowledge the stop first</source>
        <translation>Nejprve potvrďte zastavení</translation>
    </message>
</context>
<context>
    <name>capek::console::MainWindow</name>
    <message>
        <location filename="../widgets/main_window.cpp" line="106" />
        <source>Open recording</source>
        <translation>Otevřít záznam</translation>
    </message>
    <message>
        <location filename="../widgets/main_window.cpp" line="107" />
        <source>Sample records (*.csv);;All files (*)</source>
        <translation>Záznamy vzorků (*.csv);;Všechny soubory (*)</translation>
    </message>
    <message>
        <location filename="../widgets/main_window.cpp" line="213" />
        <source>Capek Console — %1</source>
        <translation>Konzole Čapek — %1</translation>
    </message>
    <message>
        <location filename="../widgets/main_window.cpp" line="214" />
        <source>Main toolbar</source>
        <translation>Hlavní lišta</translation>
    </message>
    <message>
        <location filename="../widgets/main_window.cpp" line="215" />
        <source>SOFTWARE STOP (Esc)</source>
        <translation>SOFTWAROVÉ ZASTAVENÍ (Esc)</translation>
    </message>
    <message>
        <location filename="../widgets/main_window.cpp" line="216" />
        <source>Software stop: the console latches a stop; this is not the hardware emergency stop</source>
        <translation>Softwarové zastavení: konzole zastaví a zablokuje pohyb; nejde o hardwarové nouzové zastavení</translation>
    </message>
    <message>
        <location filename="../widgets/main_window.cpp" line="217" />
        <source>Acknowledge</source>
        <translation>Potvrdit</translation>
    </message>
    <message>
        <location filename="../widgets/main_window.cpp" line="219" />
        <source>3D view</source>
        <translation>3D pohled</translation>
    </message>
    <message>
        <location filename="../widgets/main_window.cpp" line="224" />
        <source>Recording</source>
        <translation>Záznam</translation>
    </message>
    <message>
        <location filename="../widgets/main_window.cpp" line="218" />
        <source>Safety</source>
        <translation>Bezpečnost</translation>
    </message>
    <message>
        <location filename="../widgets/main_window.cpp" line="220" />
        <source>Stiffness</source>
        <translation>Tuhost</translation>
    </message>
    <message>
        <location filename="../widgets/main_window.cpp" line="221" />
        <source>Experiments</source>
        <translation>Experimenty</translation>
    </message>
    <message>
        <location filename="../widgets/main_window.cpp" line="222" />
        <source>Cleaning</source>
        <translation>Čištění</translation>
    </message>
    <message>
        <location filename="../widgets/main_window.cpp" line="223" />
        <source>Brush</source>
        <translation>Kartáč</translation>
    </message>
    <message>
        <location filename="../widgets/main_window.cpp" line="225" />
        <source>Connection</source>
        <translation>Spojení</translation>
    </message>
    <message>
        <location filename="../widgets/main_window.cpp" line="226" />
        <source>&amp;File</source>
        <translation>&amp;Soubor</translation>
    </message>
    <message>
        <location filename="../widgets/main_window.cpp" line="227" />
        <source>&amp;Open recording…</source>
        <translation>&amp;Otevřít záznam…</translation>
    </message>
    <message>
        <location filename="../widgets/main_window.cpp" line="228" />
        <source>&amp;Quit</source>
        <translation>&amp;Konec</translation>
    </message>
    <message>
        <location filename="../widgets/main_window.cpp" line="229" />
        <source>&amp;View</source>
        <translation>&amp;Zobrazit</translation>
    </message>
    <message>
        <location filename="../widgets/main_window.cpp" line="230" />
        <source>&amp;Language</source>
        <translation>&amp;Jazyk</translation>
    </message>
    <message>
        <location filename="../widgets/main_window.cpp" line="231" />
        <source>&amp;Settings</source>
        <translation>&amp;Nastavení</translation>
    </message>
    <message>
        <location filename="../widgets/main_window.cpp" line="232" />
        <source>OpenGL plot series (from the next start)</source>
        <translation>Grafy přes OpenGL (od příštího spuštění)</translation>
    </message>
    <message>
        <location filename="../widgets/main_window.cpp" line="233" />
        <source>Check connection…</source>
        <translation>Zkontrolovat spojení…</translation>
    </message>
    <message>
        <location filename="../widgets/main_window.cpp" line="235" />
        <source>Over FRI only (--robot): a monitor-only check of the robot and its link</source>
        <translation>Jen přes FRI (--robot): kontrola robota a spojení bez pohybu</translation>
    </message>
    <message>
        <location filename="../widgets/main_window.cpp" line="236" />
        <source>A monitor-only check of the robot and its link before anything moves (nothing moves)</source>
        <translation>Kontrola robota a spojení před prvním pohybem (nic se nepohne)</translation>
    </message>
    <message>
        <location filename="../widgets/main_window.cpp" line="237" />
        <source>Calibrate tool…</source>
        <translation>Kalibrovat nástroj…</translation>
    </message>
    <message>
        <location filename="../widgets/main_window.cpp" line="238" />
        <source>Measure the tool's mass, centre of mass and offsets (the arm moves, after confirmation)</source>
        <translation>Změřit hmotnost, těžiště a offsety nástroje (rameno se pohybuje, po potvrzení)</translation>
    </message>
    <message>
        <location filename="../widgets/main_window.cpp" line="245" />
        <source>Settings %1</source>
        <translation>Nastavení %1</translation>
    </message>
    <message>
        <location filename="../widgets/main_window.cpp" line="248" />
        <source>Session t = %1 s</source>
        <translation>Relace t = %1 s</translation>
    </message>
    <message>
        <location filename="../widgets/main_window.cpp" line="249" />
        <source>The console session's clock; a console recording's t_s column is the same clock</source>
        <translation>Hodiny relace konzole; sloupec t_s záznamu z konzole běží podle týchž hodin</translation>
    </message>
    <message>
        <location filename="../widgets/main_window.cpp" line="253" />
        <source>● REC %1:%2</source>
        <translation>● ZÁZNAM %1:%2</translation>
    </message>
    <message>
        <location filename="../widgets/main_window.cpp" line="272" />
        <source>the recording to %1 is stopped</source>
        <translation>záznam do %1 se zastaví</translation>
    </message>
    <message>
        <location filename="../widgets/main_window.cpp" line="273" />
        <source>the experiment is aborted</source>
        <translation>experiment se přeruší</translation>
    </message>
    <message>
        <location filename="../widgets/main_window.cpp" line="274" />
        <source>the tool calibration is aborted</source>
        <translation>kalibrace nástroje se přeruší</translation>
    </message>
    <message>
        <location filename="../widgets/main_window.cpp" line="275" />
        <source>the shoe cleaning is aborted</source>
        <translation>čištění boty se přeruší</translation>
    </message>
    <message>
        <location filename="../widgets/main_window.cpp" line="362" />
        <source>Quit Capek Console?</source>
        <translation>Ukončit Capek Console?</translation>
    </message>
    <message>
        <location filename="../widgets/main_window.cpp" line="363" />
        <source>Quitting now: %1. The arm holds where it is when the console ends.

Quit anyway?</source>
        <translation>Ukončení teď: %1. Po ukončení konzole rameno zůstane stát, kde je.

Přesto ukončit?</translation>
    </message>
</context>
<context>
    <name>capek::console::PlotPanel</name>
    <message>
        <location filename="../widgets/plot_panel.cpp" line="206" />
        <source>Window</source>
        <translation>Okno</translation>
    </message>
    <message>
        <location filename="../widgets/plot_panel.cpp" line="207" />
        <source>Resume</source>
        <translation>Pokračovat</translation>
    </message>
    <message>
        <location filename="../widgets/plot_panel.cpp" line="207" />
        <source>Pause</source>
        <translation>Pozastavit</translation>
    </message>
    <message>
        <location filename="../widgets/plot_panel.cpp" line="208" />
        <source>PAUSED — the plots stand still at t = %1 s while the robot runs on; Resume follows it live</source>
        <translation>POZASTAVENO — grafy stojí na t = %1 s, robot ale běží dál; Pokračovat je opět ukáže živě</translation>
    </message>
    <message>
        <location filename="../widgets/plot_panel.cpp" line="211" />
        <source>Scroll back</source>
        <translation>Posun zpět</translation>
    </message>
    <message>
        <location filename="../widgets/plot_panel.cpp" line="212" />
        <source>Wrench at the flange (tool-compensated) [N, Nm]</source>
        <translation>Síly a momenty na přírubě (kompenzace nástroje) [N, Nm]</translation>
    </message>
    <message>
        <location filename="../widgets/plot_panel.cpp" line="213" />
        <source>External joint torques τ_ext [Nm]</source>
        <translation>Vnější momenty v kloubech τ_ext [Nm]</translation>
    </message>
    <message>
        <location filename="../widgets/plot_panel.cpp" line="214" />
        <source>Joint positions [°]</source>
        <translation>Polohy kloubů [°]</translation>
    </message>
    <message>
        <location filename="../widgets/plot_panel.cpp" line="214" />
        <source>Deflection x_d (light) and p − r (dark) [mm]</source>
        <translation>Výchylka x_d (světle) a p − r (tmavě) [mm]</translation>
    </message>
    <message>
        <location filename="../widgets/plot_panel.cpp" line="215" />
        <source>Wrench</source>
        <translation>Síly</translation>
    </message>
    <message>
        <location filename="../widgets/plot_panel.cpp" line="215" />
        <source>τ_ext</source>
        <translation>τ_ext</translation>
    </message>
    <message>
        <location filename="../widgets/plot_panel.cpp" line="215" />
        <source>Deflection</source>
        <translation>Výchylka</translation>
    </message>
    <message>
        <location filename="../widgets/plot_panel.cpp" line="215" />
        <source>Joints</source>
        <translation>Klouby</translation>
    </message>
    <message>
        <location filename="../widgets/plot_panel.cpp" line="218" />
        <source>time [s]</source>
        <translation>čas [s]</translation>
    </message>
</context>
<context>
    <name>capek::console::RecordingPanel</name>
    <message>
        <location filename="../widgets/recording_panel.cpp" line="54" />
        <source>Recording folder</source>
        <translation>Složka záznamů</translation>
    </message>
    <message>
        <location filename="../widgets/recording_panel.cpp" line="101" />
        <source>Recording (CSV + meta.json)</source>
        <translation>Záznam (CSV + meta.json)</translation>
    </message>
    <message>
        <location filename="../widgets/recording_panel.cpp" line="102" />
        <source>Folder</source>
        <translation>Složka</translation>
    </message>
    <message>
        <location filename="../widgets/recording_panel.cpp" line="103" />
        <source>Browse…</source>
        <translation>Procházet…</translation>
    </message>
    <message>
        <location filename="../widgets/recording_panel.cpp" line="110" />
        <source>Stop recording</source>
        <translation>Zastavit záznam</translation>
    </message>
    <message>
        <location filename="../widgets/recording_panel.cpp" line="110" />
        <source>Start recording</source>
        <translation>Spustit záznam</translation>
    </message>
    <message>
        <location filename="../widgets/recording_panel.cpp" line="111" />
        <source>Recording to %1</source>
        <translation>Zaznamenává se do %1</translation>
    </message>
    <message>
        <location filename="../widgets/recording_panel.cpp" line="112" />
        <source>Not recording</source>
        <translation>Nezaznamenává se</translation>
    </message>
    <message>
        <location filename="../widgets/recording_panel.cpp" line="112" />
        <source>Last recording: %1</source>
        <translation>Poslední záznam: %1</translation>
    </message>
    <message>
        <location filename="../widgets/recording_panel.cpp" line="113" />
        <source>Samples: %1</source>
        <translation>Vzorky: %1</translation>
    </message>
    <message>
        <location filename="../widgets/recording_panel.cpp" line="114" />
        <source>Drops: %1</source>
        <translation>Ztracené: %1</translation>
    </message>
    <message>
        <location filename="../widgets/recording_panel.cpp" line="116" />
        <source>File size: %1</source>
        <translation>Velikost souboru: %1</translation>
    </message>
</context>
<context>
    <name>capek::console::ReplayPlots</name>
    <message>
        <location filename="../widgets/replay_plots.cpp" line="105" />
        <source>Wrench at the flange (raw, no controller columns) [N, Nm]</source>
        <translation>Síla a moment na přírubě (surové, bez sloupců regulátoru) [N, Nm]</translation>
    </message>
    <message>
        <location filename="../widgets/replay_plots.cpp" line="106" />
        <source>Wrench at the flange (tool-compensated) [N, Nm]</source>
        <translation>Síly a momenty na přírubě (kompenzace nástroje) [N, Nm]</translation>
    </message>
    <message>
        <location filename="../widgets/replay_plots.cpp" line="107" />
        <source>External joint torques τ_ext [Nm]</source>
        <translation>Vnější momenty v kloubech τ_ext [Nm]</translation>
    </message>
    <message>
        <location filename="../widgets/replay_plots.cpp" line="108" />
        <source>Deflection x_d (light) and p − r (dark) [mm]</source>
        <translation>Výchylka x_d (světle) a p − r (tmavě) [mm]</translation>
    </message>
    <message>
        <location filename="../widgets/replay_plots.cpp" line="108" />
        <source>Joint positions [°]</source>
        <translation>Polohy kloubů [°]</translation>
    </message>
    <message>
        <location filename="../widgets/replay_plots.cpp" line="111" />
        <source>time [s]</source>
        <translation>čas [s]</translation>
    </message>
</context>
<context>
    <name>capek::console::ReplayWindow</name>
    <message>
        <location filename="../widgets/replay_window.cpp" line="170" />
        <source>Replay — %1</source>
        <translation>Přehrávání — %1</translation>
    </message>
    <message>
        <location filename="../widgets/replay_window.cpp" line="173" />
        <location filename="../widgets/replay_window.cpp" line="179" />
        <source>Opening %1…</source>
        <translation>Otevírá se %1…</translation>
    </message>
    <message>
        <location filename="../widgets/replay_window.cpp" line="190" />
        <source>Not opened: %1 has no rows</source>
        <translation>Neotevřeno: %1 nemá žádné řádky</translation>
    </message>
    <message>
        <location filename="../widgets/replay_window.cpp" line="190" />
        <source>Not opened: %1</source>
        <translation>Neotevřeno: %1</translation>
    </message>
    <message>
        <location filename="../widgets/replay_window.cpp" line="192" />
        <source>Opened up to the last good line (%1 rows kept): %2</source>
        <translation>Otevřeno po poslední dobrý řádek (ponecháno řádků: %1): %2</translation>
    </message>
    <message>
        <location filename="../widgets/replay_window.cpp" line="194" />
        <source>The last line was cut off and is left out: %1</source>
        <translation>Poslední řádek je useknutý a je vynechán: %1</translation>
    </message>
    <message>
        <location filename="../widgets/replay_window.cpp" line="220" />
        <source>Second recording not opened: %1</source>
        <translation>Druhý záznam neotevřen: %1</translation>
    </message>
    <message>
        <location filename="../widgets/replay_window.cpp" line="228" />
        <source>Second recording opened up to the last good line: %1</source>
        <translation>Druhý záznam otevřen po poslední dobrý řádek: %1</translation>
    </message>
    <message>
        <location filename="../widgets/replay_window.cpp" line="255" />
        <source>(a recording lacks this mark: at t = 0)</source>
        <translation>(jeden ze záznamů tuto značku nemá: v t = 0)</translation>
    </message>
    <message>
        <location filename="../widgets/replay_window.cpp" line="257" />
        <source>second: %1, shifted %2 s %3</source>
        <translation>druhý: %1, posunut o %2 s %3</translation>
    </message>
    <message>
        <location filename="../widgets/replay_window.cpp" line="329" />
        <source>t = %1 s / %2 s</source>
        <translation>t = %1 s / %2 s</translation>
    </message>
    <message>
        <location filename="../widgets/replay_window.cpp" line="333" />
        <source>row %1</source>
        <translation>řádek %1</translation>
    </message>
    <message>
        <location filename="../widgets/replay_window.cpp" line="334" />
        <source>brush on</source>
        <translation>kartáč zapnut</translation>
    </message>
    <message>
        <location filename="../widgets/replay_window.cpp" line="334" />
        <source>brush off</source>
        <translation>kartáč vypnut</translation>
    </message>
    <message>
        <location filename="../widgets/replay_window.cpp" line="335" />
        <source>E-STOP</source>
        <translation>NOUZOVÉ ZASTAVENÍ</translation>
    </message>
    <message>
        <location filename="../widgets/replay_window.cpp" line="336" />
        <source>fault %1</source>
        <translation>porucha %1</translation>
    </message>
    <message>
        <location filename="../widgets/replay_window.cpp" line="336" />
        <source>no fault</source>
        <translation>bez poruchy</translation>
    </message>
    <message>
        <location filename="../widgets/replay_window.cpp" line="374" />
        <location filename="../widgets/replay_window.cpp" line="386" />
        <source>nothing to export</source>
        <translation>není co exportovat</translation>
    </message>
    <message>
        <location filename="../widgets/replay_window.cpp" line="378" />
        <source>cannot write %1</source>
        <translation>nelze zapsat %1</translation>
    </message>
    <message>
        <location filename="../widgets/replay_window.cpp" line="398" />
        <source>Second recording</source>
        <translation>Druhý záznam</translation>
    </message>
    <message>
        <location filename="../widgets/replay_window.cpp" line="399" />
        <source>Sample records (*.csv);;All files (*)</source>
        <translation>Záznamy vzorků (*.csv);;Všechny soubory (*)</translation>
    </message>
    <message>
        <location filename="../widgets/replay_window.cpp" line="404" />
        <source>Export the visible range as PNG</source>
        <translation>Export viditelného úseku do PNG</translation>
    </message>
    <message>
        <location filename="../widgets/replay_window.cpp" line="405" />
        <source>PNG images (*.png)</source>
        <translation>Obrázky PNG (*.png)</translation>
    </message>
    <message>
        <location filename="../widgets/replay_window.cpp" line="408" />
        <source>Saved %1</source>
        <translation>Uloženo %1</translation>
    </message>
    <message>
        <location filename="../widgets/replay_window.cpp" line="408" />
        <location filename="../widgets/replay_window.cpp" line="418" />
        <source>Not saved: %1</source>
        <translation>Neuloženo: %1</translation>
    </message>
    <message>
        <location filename="../widgets/replay_window.cpp" line="412" />
        <source>Export the visible range as CSV</source>
        <translation>Export viditelného úseku do CSV</translation>
    </message>
    <message>
        <location filename="../widgets/replay_window.cpp" line="413" />
        <source>Sample records (*.csv)</source>
        <translation>Záznamy vzorků (*.csv)</translation>
    </message>
    <message>
        <location filename="../widgets/replay_window.cpp" line="417" />
        <source>Saved %1 rows to %2</source>
        <translation>Uloženo řádků: %1 do %2</translation>
    </message>
    <message>
        <location filename="../widgets/replay_window.cpp" line="439" />
        <source>Pause</source>
        <translation>Pozastavit</translation>
    </message>
    <message>
        <location filename="../widgets/replay_window.cpp" line="439" />
        <source>Play</source>
        <translation>Přehrát</translation>
    </message>
    <message>
        <location filename="../widgets/replay_window.cpp" line="440" />
        <source>Speed</source>
        <translation>Rychlost</translation>
    </message>
    <message>
        <location filename="../widgets/replay_window.cpp" line="441" />
        <source>Window</source>
        <translation>Okno</translation>
    </message>
    <message>
        <location filename="../widgets/replay_window.cpp" line="446" />
        <source>whole</source>
        <translation>celý</translation>
    </message>
    <message>
        <location filename="../widgets/replay_window.cpp" line="449" />
        <source>Second recording…</source>
        <translation>Druhý záznam…</translation>
    </message>
    <message>
        <location filename="../widgets/replay_window.cpp" line="450" />
        <source>aligned</source>
        <translation>zarovnat</translation>
    </message>
    <message>
        <location filename="../widgets/replay_window.cpp" line="451" />
        <source>at t = 0</source>
        <translation>v t = 0</translation>
    </message>
    <message>
        <location filename="../widgets/replay_window.cpp" line="451" />
        <source>at brush on</source>
        <translation>na zapnutí kartáče</translation>
    </message>
    <message>
        <location filename="../widgets/replay_window.cpp" line="451" />
        <source>at the first fault</source>
        <translation>na první poruchu</translation>
    </message>
    <message>
        <location filename="../widgets/replay_window.cpp" line="451" />
        <source>at the first e-stop</source>
        <translation>na první nouzové zastavení</translation>
    </message>
    <message>
        <location filename="../widgets/replay_window.cpp" line="453" />
        <source>3D view (replay)</source>
        <translation>3D pohled (přehrávání)</translation>
    </message>
    <message>
        <location filename="../widgets/replay_window.cpp" line="454" />
        <source>Recording</source>
        <translation>Záznam</translation>
    </message>
    <message>
        <location filename="../widgets/replay_window.cpp" line="455" />
        <source>Report</source>
        <translation>Zpráva</translation>
    </message>
    <message>
        <location filename="../widgets/replay_window.cpp" line="456" />
        <source>&amp;File</source>
        <translation>&amp;Soubor</translation>
    </message>
    <message>
        <location filename="../widgets/replay_window.cpp" line="457" />
        <source>Open a second recording…</source>
        <translation>Otevřít druhý záznam…</translation>
    </message>
    <message>
        <location filename="../widgets/replay_window.cpp" line="458" />
        <source>Export the visible range as PNG…</source>
        <translation>Exportovat viditelný úsek do PNG…</translation>
    </message>
    <message>
        <location filename="../widgets/replay_window.cpp" line="459" />
        <source>Export the visible range as CSV…</source>
        <translation>Exportovat viditelný úsek do CSV…</translation>
    </message>
    <message>
        <location filename="../widgets/replay_window.cpp" line="460" />
        <source>&amp;Close</source>
        <translation>&amp;Zavřít</translation>
    </message>
</context>
<context>
    <name>capek::console::SafetyPanel</name>
    <message>
        <location filename="../widgets/safety_panel.cpp" line="115" />
        <source>Safety state</source>
        <translation>Stav bezpečnosti</translation>
    </message>
    <message>
        <location filename="../widgets/safety_panel.cpp" line="116" />
        <source>smartPAD e-stop</source>
        <translation>Nouzové zastavení smartPADu</translation>
    </message>
    <message>
        <location filename="../widgets/safety_panel.cpp" line="117" />
        <source>External e-stop, channel A (signals 1, 2)</source>
        <translation>Externí nouzové zastavení, kanál A (signály 1, 2)</translation>
    </message>
    <message>
        <location filename="../widgets/safety_panel.cpp" line="118" />
        <source>External e-stop, channel B (signals 10, 11)</source>
        <translation>Externí nouzové zastavení, kanál B (signály 10, 11)</translation>
    </message>
    <message>
        <location filename="../widgets/safety_panel.cpp" line="119" />
        <source>Partner robot circuit</source>
        <translation>Okruh partnerského robotu</translation>
    </message>
    <message>
        <location filename="../widgets/safety_panel.cpp" line="120" />
        <source>Robot safety state</source>
        <translation>Bezpečnostní stav robotu</translation>
    </message>
    <message>
        <location filename="../widgets/safety_panel.cpp" line="121" />
        <source>Operation mode</source>
        <translation>Provozní režim</translation>
    </message>
    <message>
        <location filename="../widgets/safety_panel.cpp" line="122" />
        <source>Drives (A1…A7)</source>
        <translation>Pohony (A1…A7)</translation>
    </message>
    <message>
        <location filename="../widgets/safety_panel.cpp" line="123" />
        <source>Link session</source>
        <translation>Relace spojení</translation>
    </message>
    <message>
        <location filename="../widgets/safety_panel.cpp" line="124" />
        <source>Link quality</source>
        <translation>Kvalita spojení</translation>
    </message>
    <message>
        <location filename="../widgets/safety_panel.cpp" line="125" />
        <source>Supervisor (latched)</source>
        <translation>Dohled (zablokováno)</translation>
    </message>
    <message>
        <location filename="../widgets/safety_panel.cpp" line="126" />
        <source>Simulated cell: hardware inputs</source>
        <translation>Simulovaná buňka: hardwarové vstupy</translation>
    </message>
    <message>
        <location filename="../widgets/safety_panel.cpp" line="127" />
        <source>Simulated cell: hardware inputs (not available over FRI)</source>
        <translation>Simulovaná buňka: hardwarové vstupy (přes FRI nedostupné)</translation>
    </message>
    <message>
        <location filename="../widgets/safety_panel.cpp" line="128" />
        <source>Press smartPAD e-stop</source>
        <translation>Stisknout nouzové zastavení smartPADu</translation>
    </message>
    <message>
        <location filename="../widgets/safety_panel.cpp" line="129" />
        <source>Open external channel A</source>
        <translation>Rozpojit externí kanál A</translation>
    </message>
    <message>
        <location filename="../widgets/safety_panel.cpp" line="130" />
        <source>Open external channel B</source>
        <translation>Rozpojit externí kanál B</translation>
    </message>
    <message>
        <location filename="../widgets/safety_panel.cpp" line="131" />
        <source>Press partner's e-stop</source>
        <translation>Stisknout nouzové zastavení partnera</translation>
    </message>
    <message>
        <location filename="../widgets/safety_panel.cpp" line="132" />
        <source>Jumper plug fitted (robots apart)</source>
        <translation>Propojka zasunuta (roboty odděleně)</translation>
    </message>
    <message>
        <location filename="../widgets/safety_panel.cpp" line="133" />
        <source>I/O box (40 signals)</source>
        <translation>I/O box (40 signálů)</translation>
    </message>
    <message>
        <location filename="../widgets/safety_panel.cpp" line="134" />
        <source>No.</source>
        <translation>Č.</translation>
    </message>
    <message>
        <location filename="../widgets/safety_panel.cpp" line="134" />
        <source>Signal</source>
        <translation>Signál</translation>
    </message>
    <message>
        <location filename="../widgets/safety_panel.cpp" line="134" />
        <source>Value</source>
        <translation>Hodnota</translation>
    </message>
    <message>
        <location filename="../widgets/safety_panel.cpp" line="140" />
        <source>PRESSED</source>
        <translation>STISKNUTO</translation>
    </message>
    <message>
        <location filename="../widgets/safety_panel.cpp" line="140" />
        <source>released</source>
        <translation>uvolněno</translation>
    </message>
    <message>
        <location filename="../widgets/safety_panel.cpp" line="142" />
        <location filename="../widgets/safety_panel.cpp" line="148" />
        <source>OPEN (stop)</source>
        <translation>ROZPOJENO (stop)</translation>
    </message>
    <message>
        <location filename="../widgets/safety_panel.cpp" line="142" />
        <location filename="../widgets/safety_panel.cpp" line="148" />
        <source>closed</source>
        <translation>sepnuto</translation>
    </message>
    <message>
        <location filename="../widgets/safety_panel.cpp" line="147" />
        <source>jumper plug</source>
        <translation>propojka</translation>
    </message>
    <message>
        <location filename="../widgets/safety_panel.cpp" line="147" />
        <source>cross-link</source>
        <translation>křížové propojení</translation>
    </message>
    <message>
        <location filename="../widgets/safety_panel.cpp" line="158" />
        <source>all %1</source>
        <translation>všechny %1</translation>
    </message>
    <message>
        <location filename="../widgets/safety_panel.cpp" line="169" />
        <source>none</source>
        <translation>žádné</translation>
    </message>
</context>
<context>
    <name>capek::console::SettingsEditor</name>
    <message>
        <location filename="../widgets/settings_editor.cpp" line="86" />
        <location filename="../widgets/settings_editor.cpp" line="89" />
        <source>Load controller settings</source>
        <translation>Načíst nastavení regulátoru</translation>
    </message>
    <message>
        <location filename="../widgets/settings_editor.cpp" line="87" />
        <source>YAML (*.yaml *.yml);;All files (*)</source>
        <translation>YAML (*.yaml *.yml);;Všechny soubory (*)</translation>
    </message>
    <message>
        <location filename="../widgets/settings_editor.cpp" line="92" />
        <location filename="../widgets/settings_editor.cpp" line="95" />
        <source>Save controller settings</source>
        <translation>Uložit nastavení regulátoru</translation>
    </message>
    <message>
        <location filename="../widgets/settings_editor.cpp" line="93" />
        <source>YAML (*.yaml *.yml)</source>
        <translation>YAML (*.yaml *.yml)</translation>
    </message>
    <message>
        <location filename="../widgets/settings_editor.cpp" line="142" />
        <source>Compliance controller</source>
        <translation>Regulátor poddajnosti</translation>
    </message>
    <message>
        <location filename="../widgets/settings_editor.cpp" line="143" />
        <source>Mode</source>
        <translation>Režim</translation>
    </message>
    <message>
        <location filename="../widgets/settings_editor.cpp" line="144" />
        <source>thesis (joint P regulator)</source>
        <translation>podle práce (P regulátor kloubů)</translation>
    </message>
    <message>
        <location filename="../widgets/settings_editor.cpp" line="145" />
        <source>robust (Cartesian admittance)</source>
        <translation>robustní (kartézská admitance)</translation>
    </message>
    <message>
        <location filename="../widgets/settings_editor.cpp" line="146" />
        <source>Stiffness K (x y z | rx ry rz)</source>
        <translation>Tuhost K (x y z | rx ry rz)</translation>
    </message>
    <message>
        <location filename="../widgets/settings_editor.cpp" line="146" />
        <source>Joint gains K_p (A1…A7)</source>
        <translation>Zesílení kloubů K_p (A1…A7)</translation>
    </message>
    <message>
        <location filename="../widgets/settings_editor.cpp" line="147" />
        <source>Virtual mass M (robust mode)</source>
        <translation>Virtuální hmotnost M (robustní režim)</translation>
    </message>
    <message>
        <location filename="../widgets/settings_editor.cpp" line="147" />
        <source>Damping ratio ζ (robust mode)</source>
        <translation>Poměrný útlum ζ (robustní režim)</translation>
    </message>
    <message>
        <location filename="../widgets/settings_editor.cpp" line="148" />
        <source>Force reference F_ref</source>
        <translation>Žádaná síla F_ref</translation>
    </message>
    <message>
        <location filename="../widgets/settings_editor.cpp" line="149" />
        <source>N/m | Nm/rad</source>
        <translation>N/m | Nm/rad</translation>
    </message>
    <message>
        <location filename="../widgets/settings_editor.cpp" line="149" />
        <source>1</source>
        <translation>1</translation>
    </message>
    <message>
        <location filename="../widgets/settings_editor.cpp" line="149" />
        <source>kg | kg·m²</source>
        <translation>kg | kg·m²</translation>
    </message>
    <message>
        <location filename="../widgets/settings_editor.cpp" line="149" />
        <source>N | Nm</source>
        <translation>N | Nm</translation>
    </message>
    <message>
        <location filename="../widgets/settings_editor.cpp" line="152" />
        <source>Apply</source>
        <translation>Použít</translation>
    </message>
    <message>
        <location filename="../widgets/settings_editor.cpp" line="153" />
        <source>Revert</source>
        <translation>Vrátit</translation>
    </message>
    <message>
        <location filename="../widgets/settings_editor.cpp" line="154" />
        <source>Load…</source>
        <translation>Načíst…</translation>
    </message>
    <message>
        <location filename="../widgets/settings_editor.cpp" line="155" />
        <source>Save…</source>
        <translation>Uložit…</translation>
    </message>
    <message>
        <location filename="../widgets/settings_editor.cpp" line="178" />
        <source>%1[%2]: not a number</source>
        <translation>%1[%2]: není číslo</translation>
    </message>
    <message>
        <location filename="../widgets/settings_editor.cpp" line="217" />
        <source>Active settings: %1 — edited: %2 (not applied)</source>
        <translation>Aktivní nastavení: %1 — upravené: %2 (nepoužito)</translation>
    </message>
    <message>
        <location filename="../widgets/settings_editor.cpp" line="218" />
        <source>Active settings: %1</source>
        <translation>Aktivní nastavení: %1</translation>
    </message>
    <message>
        <location filename="../widgets/settings_editor.cpp" line="236" />
        <source>the edited settings are not valid: %1</source>
        <translation>upravené nastavení není platné: %1</translation>
    </message>
</context>
<context>
    <name>capek::console::StopBanner</name>
    <message>
        <location filename="../widgets/stop_banner.cpp" line="71" />
        <source>Acknowledge</source>
        <translation>Potvrdit</translation>
    </message>
    <message>
        <location filename="../widgets/stop_banner.cpp" line="72" />
        <source>Clears a latched stop once its cause is gone (resets the cabinet first)</source>
        <translation>Zruší zablokované zastavení, jakmile pomine příčina (nejprve resetuje rozvaděč)</translation>
    </message>
    <message>
        <location filename="../widgets/stop_banner.cpp" line="107" />
        <source>Datagrams refused: %1</source>
        <translation>Odmítnuté datagramy: %1</translation>
    </message>
    <message>
        <location filename="../widgets/stop_banner.cpp" line="103" />
        <source>WAITING for the robot's FRI session</source>
        <translation>ČEKÁ na relaci FRI robotu</translation>
    </message>
    <message>
        <location filename="../widgets/stop_banner.cpp" line="90" />
        <source>T1: the flange at most %1 mm/s</source>
        <translation>T1: příruba nejvýše %1 mm/s</translation>
    </message>
    <message>
        <location filename="../widgets/stop_banner.cpp" line="97" />
        <source>REFUSED: the robot's FRI period is %1 ms, at which the console's settings are not valid</source>
        <translation>ODMÍTNUTO: perioda FRI robotu je %1 ms a nastavení konzole pro ni neplatí</translation>
    </message>
    <message>
        <location filename="../widgets/stop_banner.cpp" line="99" />
        <source>Nothing is commanded: the robot is answered with its own position. %1. Change the settings, or the FRI application's send period, and start it again.</source>
        <translation>Nic se neřídí: robotu se odpovídá jeho vlastní polohou. %1. Změňte nastavení nebo periodu odesílání aplikace FRI a spusťte ji znovu.</translation>
    </message>
    <message>
        <location filename="../widgets/stop_banner.cpp" line="104" />
        <source>Start the FRI application on the smartPAD; nothing moves until it is commanding</source>
        <translation>Spusťte aplikaci FRI na smartPADu; nic se nepohne, dokud neřídí</translation>
    </message>
    <message>
        <location filename="../widgets/stop_banner.cpp" line="110" />
        <source>WAITING FOR CONFIRMATION: %1</source>
        <translation>ČEKÁ SE NA POTVRZENÍ: %1</translation>
    </message>
    <message>
        <location filename="../widgets/stop_banner.cpp" line="111" />
        <source>Nothing starts until you answer the question; the arm holds where it is</source>
        <translation>Dokud na otázku neodpovíte, nic se nespustí; rameno stojí, kde je</translation>
    </message>
    <message>
        <location filename="../widgets/stop_banner.cpp" line="113" />
        <source>STOPPED: %1</source>
        <translation>ZASTAVENO: %1</translation>
    </message>
    <message>
        <location filename="../widgets/stop_banner.cpp" line="116" />
        <source>Acknowledge refused: %1</source>
        <translation>Potvrzení odmítnuto: %1</translation>
    </message>
    <message>
        <location filename="../widgets/stop_banner.cpp" line="119" />
        <source>RUNNING — shoe cleaning in progress</source>
        <translation>BĚŽÍ — probíhá čištění boty</translation>
    </message>
    <message>
        <location filename="../widgets/stop_banner.cpp" line="120" />
        <source>Software stop (Esc) stops it; after the Acknowledge you are asked whether to resume</source>
        <translation>Softwarové zastavení (Esc) je zastaví; po potvrzení zastavení přijde dotaz, zda pokračovat</translation>
    </message>
    <message>
        <location filename="../widgets/stop_banner.cpp" line="122" />
        <source>RUNNING — experiment in progress</source>
        <translation>CHOD — probíhá experiment</translation>
    </message>
    <message>
        <location filename="../widgets/stop_banner.cpp" line="123" />
        <location filename="../widgets/stop_banner.cpp" line="126" />
        <source>Software stop (Esc) aborts it</source>
        <translation>Softwarové zastavení (Esc) jej přeruší</translation>
    </message>
    <message>
        <location filename="../widgets/stop_banner.cpp" line="125" />
        <source>RUNNING — tool calibration in progress</source>
        <translation>CHOD — probíhá kalibrace nástroje</translation>
    </message>
    <message>
        <location filename="../widgets/stop_banner.cpp" line="128" />
        <source>RUNNING — moving to %1, %2 s left</source>
        <translation>CHOD — přesun do %1, zbývá %2 s</translation>
    </message>
    <message>
        <location filename="../widgets/stop_banner.cpp" line="129" />
        <source>Software stop (Esc) stops the arm where it is</source>
        <translation>Softwarové zastavení (Esc) zastaví rameno, kde je</translation>
    </message>
    <message>
        <location filename="../widgets/stop_banner.cpp" line="131" />
        <source>RUNNING — motion allowed</source>
        <translation>CHOD — pohyb povolen</translation>
    </message>
    <message>
        <location filename="../widgets/stop_banner.cpp" line="132" />
        <source>No stop latched</source>
        <translation>Žádné zablokované zastavení</translation>
    </message>
    <message>
        <location filename="../widgets/stop_banner.cpp" line="135" />
        <source>smartPAD e-stop pressed</source>
        <translation>nouzové zastavení smartPADu stisknuto</translation>
    </message>
    <message>
        <location filename="../widgets/stop_banner.cpp" line="136" />
        <source>external e-stop open</source>
        <translation>externí nouzové zastavení rozpojeno</translation>
    </message>
    <message>
        <location filename="../widgets/stop_banner.cpp" line="137" />
        <source>partner circuit open</source>
        <translation>okruh partnera rozpojen</translation>
    </message>
    <message>
        <location filename="../widgets/stop_banner.cpp" line="138" />
        <source>cabinet: %1</source>
        <translation>rozvaděč: %1</translation>
    </message>
    <message>
        <location filename="../widgets/stop_banner.cpp" line="139" />
        <source>Hardware e-stops: all released</source>
        <translation>Hardwarová nouzová zastavení: všechna uvolněna</translation>
    </message>
    <message>
        <location filename="../widgets/stop_banner.cpp" line="140" />
        <source>Hardware: %1</source>
        <translation>Hardware: %1</translation>
    </message>
    <message>
        <location filename="../widgets/stop_banner.cpp" line="148" />
        <source>● Recording to %1 — %2:%3, %4 samples, %5 dropped</source>
        <translation>● Záznam do %1 — %2:%3, %4 vzorků, %5 ztracených</translation>
    </message>
</context>
<context>
    <name>capek::console::TimingPanel</name>
    <message>
        <location filename="../widgets/timing_panel.cpp" line="57" />
        <source>Connection and timing</source>
        <translation>Spojení a časování</translation>
    </message>
    <message>
        <location filename="../widgets/timing_panel.cpp" line="63" />
        <source>Connected to: %1 (%2)</source>
        <translation>Připojeno k: %1 (%2)</translation>
    </message>
    <message>
        <location filename="../widgets/timing_panel.cpp" line="65" />
        <source>Period: %1 ms</source>
        <translation>Perioda: %1 ms</translation>
    </message>
    <message>
        <location filename="../widgets/timing_panel.cpp" line="66" />
        <source>Period: %1 ms (the robot's FRI period, followed)</source>
        <translation>Perioda: %1 ms (perioda FRI robotu, sledovaná)</translation>
    </message>
    <message>
        <location filename="../widgets/timing_panel.cpp" line="68" />
        <source>Cycle cost: median %1 µs, p99 %2 µs</source>
        <translation>Doba cyklu: medián %1 µs, p99 %2 µs</translation>
    </message>
    <message>
        <location filename="../widgets/timing_panel.cpp" line="71" />
        <source>Cycle jitter: median %1 µs, p99 %2 µs</source>
        <translation>Kolísání cyklu: medián %1 µs, p99 %2 µs</translation>
    </message>
    <message>
        <location filename="../widgets/timing_panel.cpp" line="79" />
        <source>Session: %1, quality %2</source>
        <translation>Relace: %1, kvalita %2</translation>
    </message>
    <message>
        <location filename="../widgets/timing_panel.cpp" line="80" />
        <source>Session: none — waiting for the robot (%1 lost so far)</source>
        <translation>Relace: žádná — čeká se na robot (dosud ztraceno %1×)</translation>
    </message>
    <message>
        <location filename="../widgets/timing_panel.cpp" line="82" />
        <source>Reply latency: p50 %1 µs, p99.9 %2 µs (%3 replies, %4 late, %5 dropped)</source>
        <translation>Latence odpovědi: p50 %1 µs, p99,9 %2 µs (%3 odpovědí, %4 pozdě, %5 zahozeno)</translation>
    </message>
    <message>
        <location filename="../widgets/timing_panel.cpp" line="89" />
        <source>Reply latency: — (no reply yet)</source>
        <translation>Latence odpovědi: — (zatím žádná odpověď)</translation>
    </message>
    <message>
        <location filename="../widgets/timing_panel.cpp" line="91" />
        <source>Session: embedded, always commanding</source>
        <translation>Relace: vestavěná, vždy řídí</translation>
    </message>
    <message>
        <location filename="../widgets/timing_panel.cpp" line="92" />
        <source>Link latency: — (embedded simulation, no network)</source>
        <translation>Zpoždění spojení: — (vestavěná simulace, bez sítě)</translation>
    </message>
    <message>
        <location filename="../widgets/timing_panel.cpp" line="94" />
        <source>GUI: drains every %1 ms, %2 samples dropped by the GUI ring</source>
        <translation>GUI: vybírá každých %1 ms, %2 vzorků ztraceno v kruhu GUI</translation>
    </message>
</context>
<context>
    <name>main</name>
    <message>
        <location filename="../app/capek-console/main.cpp" line="110" />
        <source>embedded simulated cell</source>
        <translation>vestavěná simulovaná buňka</translation>
    </message>
    <message>
        <location filename="../app/capek-console/main.cpp" line="133" />
        <source>robot %1 over FRI %2</source>
        <translation>robot %1 přes FRI %2</translation>
    </message>
    <message>
        <location filename="../app/capek-console/main.cpp" line="135" />
        <source>robot %1 over FRI</source>
        <translation>robot %1 přes FRI</translation>
    </message>
</context>
</TS>