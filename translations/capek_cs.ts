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
        <location filename="../widgets/replay_info.cpp" line="32" />
        <source>File</source>
        <translation>Soubor</translation>
    </message>
    <message>
        <location filename="../widgets/replay_info.cpp" line="33" />
        <source>CSV</source>
        <translation>CSV</translation>
    </message>
    <message>
        <location filename="../widgets/replay_info.cpp" line="34" />
        <source>Rows</source>
        <translation>Řádky</translation>
    </message>
    <message>
        <location filename="../widgets/replay_info.cpp" line="35" />
        <source>Time</source>
        <translation>Čas</translation>
    </message>
    <message>
        <location filename="../widgets/replay_info.cpp" line="35" />
        <source>%1 s to %2 s</source>
        <translation>%1 s až %2 s</translation>
    </message>
    <message>
        <location filename="../widgets/replay_info.cpp" line="36" />
        <source>Columns</source>
        <translation>Sloupce</translation>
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
        <translation>Začátek (UTC)</translation>
    </message>
    <message>
        <location filename="../widgets/replay_info.cpp" line="50" />
        <source>Command line</source>
        <translation>Příkazový řádek</translation>
    </message>
    <message>
        <location filename="../widgets/replay_info.cpp" line="51" />
        <source>Period</source>
        <translation>Perioda</translation>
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
        <translation>Nástroj</translation>
    </message>
    <message>
        <location filename="../widgets/replay_info.cpp" line="54" />
        <source>Controller mode</source>
        <translation>Režim regulátoru</translation>
    </message>
    <message>
        <location filename="../widgets/replay_info.cpp" line="54" />
        <source>none</source>
        <translation>žádné</translation>
    </message>
    <message>
        <location filename="../widgets/replay_info.cpp" line="55" />
        <source>Random seed</source>
        <translation>Náhodné semínko</translation>
    </message>
    <message>
        <location filename="../widgets/replay_info.cpp" line="58" />
        <source>Parameters</source>
        <translation>Parametry</translation>
    </message>
    <message>
        <location filename="../widgets/replay_info.cpp" line="67" />
        <source>Fault codes</source>
        <translation>Kódy poruch</translation>
    </message>
    <message>
        <location filename="../widgets/replay_info.cpp" line="73" />
        <source>Settings</source>
        <translation>Nastavení</translation>
    </message>
</context>
<context>
    <name>TargetText</name>
    <message>
        <location filename="../widgets/target_text.cpp" line="26" />
        <source>Target: %1</source>
        <translation>Cíl: %1</translation>
    </message>
    <message>
        <location filename="../widgets/target_text.cpp" line="27" />
        <source>Target: %1 — %2</source>
        <translation>Cíl: %1 — %2</translation>
    </message>
    <message>
        <location filename="../widgets/target_text.cpp" line="29" />
        <source>Duration: %1</source>
        <translation>Doba: %1</translation>
    </message>
    <message>
        <location filename="../widgets/target_text.cpp" line="30" />
        <source>The target is shown in blue in the 3D view.</source>
        <translation>Cíl je modře zobrazen ve 3D pohledu.</translation>
    </message>
</context>
<context>
    <name>Texts</name>
    <message>
        <location filename="../widgets/cause_texts.cpp" line="39" />
        <location filename="../widgets/texts.cpp" line="10" />
        <source>no stop</source>
        <translation>bez zastavení</translation>
    </message>
    <message>
        <location filename="../widgets/cause_texts.cpp" line="40" />
        <source>software stop pressed on the console</source>
        <translation>na konzoli stisknuto softwarové zastavení</translation>
    </message>
    <message>
        <location filename="../widgets/cause_texts.cpp" line="41" />
        <source>smartPAD e-stop pressed</source>
        <translation>nouzové zastavení smartPADu stisknuto</translation>
    </message>
    <message>
        <location filename="../widgets/cause_texts.cpp" line="43" />
        <source>external e-stop channels A and B open</source>
        <translation>externí nouzové zastavení: rozpojeny kanály A i B</translation>
    </message>
    <message>
        <location filename="../widgets/cause_texts.cpp" line="44" />
        <source>external channel A open</source>
        <translation>externí kanál A rozpojen</translation>
    </message>
    <message>
        <location filename="../widgets/cause_texts.cpp" line="44" />
        <source>external channel B open</source>
        <translation>externí kanál B rozpojen</translation>
    </message>
    <message>
        <location filename="../widgets/cause_texts.cpp" line="45" />
        <source>partner robot's e-stop pressed, or the jumper plug removed</source>
        <translation>stisknuto nouzové zastavení partnerského robota, nebo vytažena propojka</translation>
    </message>
    <message>
        <location filename="../widgets/cause_texts.cpp" line="46" />
        <source>robot controller in %1</source>
        <translation>řídicí jednotka robota: %1</translation>
    </message>
    <message>
        <location filename="../widgets/cause_texts.cpp" line="48" />
        <source>drives not all on (%1 %2)</source>
        <translation>pohony nejsou všechny zapnuté (%1 %2)</translation>
    </message>
    <message>
        <location filename="../widgets/cause_texts.cpp" line="50" />
        <source>link to the robot lost: no state since the session ended</source>
        <translation>spojení s robotem ztraceno: od konce relace nepřišel žádný stav</translation>
    </message>
    <message>
        <location filename="../widgets/cause_texts.cpp" line="51" />
        <source>invalid measurement %1</source>
        <translation>neplatné měření %1</translation>
    </message>
    <message>
        <location filename="../widgets/cause_texts.cpp" line="52" />
        <source>the controller computed an invalid command %1</source>
        <translation>regulátor vypočítal neplatný povel %1</translation>
    </message>
    <message>
        <location filename="../widgets/cause_texts.cpp" line="54" />
        <source>control period %1 s is not valid</source>
        <translation>perioda řízení %1 s není platná</translation>
    </message>
    <message>
        <location filename="../widgets/cause_texts.cpp" line="55" />
        <source>command step of %1 is %2, more than its velocity limit allows (%3)</source>
        <translation>krok povelu kloubu %1 je %2, víc, než dovoluje jeho mez rychlosti (%3)</translation>
    </message>
    <message>
        <location filename="../widgets/cause_texts.cpp" line="59" />
        <source>%1 commanded to %2, outside its range %3 to %4</source>
        <translation>%1 má povel na %2, mimo svůj rozsah %3 až %4</translation>
    </message>
    <message>
        <location filename="../widgets/cause_texts.cpp" line="61" />
        <source>%1 at %2, within %3 of its limit %4</source>
        <translation>%1 je na %2, blíž než %3 ke své mezi %4</translation>
    </message>
    <message>
        <location filename="../widgets/cause_texts.cpp" line="64" />
        <source>torque %1 N m over the limit %2 N m</source>
        <translation>moment %1 N m nad mezí %2 N m</translation>
    </message>
    <message>
        <location filename="../widgets/cause_texts.cpp" line="65" />
        <source>force %1 N over the limit %2 N</source>
        <translation>síla %1 N nad mezí %2 N</translation>
    </message>
    <message>
        <location filename="../widgets/cause_texts.cpp" line="67" />
        <source>FRI link quality %1 while %2; good or better is needed</source>
        <translation>kvalita spojení FRI %1 ve stavu %2; je potřeba alespoň dobrá</translation>
    </message>
    <message>
        <location filename="../widgets/texts.cpp" line="11" />
        <source>software stop (console)</source>
        <translation>softwarové zastavení (konzole)</translation>
    </message>
    <message>
        <location filename="../widgets/texts.cpp" line="12" />
        <source>smartPAD emergency stop</source>
        <translation>nouzové zastavení smartPADu</translation>
    </message>
    <message>
        <location filename="../widgets/texts.cpp" line="13" />
        <source>external emergency stop</source>
        <translation>externí nouzové zastavení</translation>
    </message>
    <message>
        <location filename="../widgets/texts.cpp" line="14" />
        <source>partner robot's emergency stop</source>
        <translation>nouzové zastavení partnerského robotu</translation>
    </message>
    <message>
        <location filename="../widgets/texts.cpp" line="15" />
        <source>robot safety stop</source>
        <translation>bezpečnostní zastavení robotu</translation>
    </message>
    <message>
        <location filename="../widgets/texts.cpp" line="16" />
        <source>drives off</source>
        <translation>pohony vypnuty</translation>
    </message>
    <message>
        <location filename="../widgets/cause_texts.cpp" line="49" />
        <location filename="../widgets/texts.cpp" line="17" />
        <source>link silent</source>
        <translation>spojení mlčí</translation>
    </message>
    <message>
        <location filename="../widgets/texts.cpp" line="18" />
        <source>non-finite measurement</source>
        <translation>nekonečné nebo neplatné měření</translation>
    </message>
    <message>
        <location filename="../widgets/texts.cpp" line="19" />
        <source>non-finite command</source>
        <translation>nekonečný nebo neplatný příkaz</translation>
    </message>
    <message>
        <location filename="../widgets/texts.cpp" line="20" />
        <source>command step too large</source>
        <translation>příliš velký krok příkazu</translation>
    </message>
    <message>
        <location filename="../widgets/texts.cpp" line="21" />
        <source>joint limit margin</source>
        <translation>rezerva u limitu kloubu</translation>
    </message>
    <message>
        <location filename="../widgets/texts.cpp" line="22" />
        <source>force/torque limit</source>
        <translation>limit síly/momentu</translation>
    </message>
    <message>
        <location filename="../widgets/texts.cpp" line="23" />
        <source>connection quality too low</source>
        <translation>příliš nízká kvalita spojení</translation>
    </message>
    <message>
        <location filename="../widgets/texts.cpp" line="24" />
        <source>link lost</source>
        <translation>spojení ztraceno</translation>
    </message>
    <message>
        <location filename="../widgets/texts.cpp" line="26" />
        <source>unknown (%1)</source>
        <translation>neznámý (%1)</translation>
    </message>
    <message>
        <location filename="../widgets/texts.cpp" line="31" />
        <source>normal</source>
        <translation>normální</translation>
    </message>
    <message>
        <location filename="../widgets/texts.cpp" line="32" />
        <source>safety stop 0</source>
        <translation>bezpečnostní zastavení 0</translation>
    </message>
    <message>
        <location filename="../widgets/texts.cpp" line="33" />
        <source>safety stop 1</source>
        <translation>bezpečnostní zastavení 1</translation>
    </message>
    <message>
        <location filename="../widgets/texts.cpp" line="34" />
        <source>safety stop 2</source>
        <translation>bezpečnostní zastavení 2</translation>
    </message>
    <message>
        <location filename="../widgets/texts.cpp" line="41" />
        <source>T1 (reduced speed)</source>
        <translation>T1 (snížená rychlost)</translation>
    </message>
    <message>
        <location filename="../widgets/texts.cpp" line="42" />
        <source>T2</source>
        <translation>T2</translation>
    </message>
    <message>
        <location filename="../widgets/texts.cpp" line="43" />
        <source>automatic</source>
        <translation>automatický</translation>
    </message>
    <message>
        <location filename="../widgets/texts.cpp" line="50" />
        <source>off</source>
        <translation>vyp.</translation>
    </message>
    <message>
        <location filename="../widgets/texts.cpp" line="51" />
        <source>switching</source>
        <translation>přepíná</translation>
    </message>
    <message>
        <location filename="../widgets/texts.cpp" line="52" />
        <source>on</source>
        <translation>zap.</translation>
    </message>
    <message>
        <location filename="../widgets/texts.cpp" line="59" />
        <source>idle</source>
        <translation>nečinné</translation>
    </message>
    <message>
        <location filename="../widgets/texts.cpp" line="60" />
        <source>monitoring (wait)</source>
        <translation>sledování (čeká)</translation>
    </message>
    <message>
        <location filename="../widgets/texts.cpp" line="61" />
        <source>monitoring (ready)</source>
        <translation>sledování (připraveno)</translation>
    </message>
    <message>
        <location filename="../widgets/texts.cpp" line="62" />
        <source>commanding (wait)</source>
        <translation>řízení (čeká)</translation>
    </message>
    <message>
        <location filename="../widgets/texts.cpp" line="63" />
        <source>commanding (active)</source>
        <translation>řízení (aktivní)</translation>
    </message>
    <message>
        <location filename="../widgets/texts.cpp" line="70" />
        <source>poor</source>
        <translation>špatná</translation>
    </message>
    <message>
        <location filename="../widgets/texts.cpp" line="71" />
        <source>fair</source>
        <translation>slušná</translation>
    </message>
    <message>
        <location filename="../widgets/texts.cpp" line="72" />
        <source>good</source>
        <translation>dobrá</translation>
    </message>
    <message>
        <location filename="../widgets/texts.cpp" line="73" />
        <source>excellent</source>
        <translation>výborná</translation>
    </message>
    <message>
        <location filename="../widgets/texts.cpp" line="84" />
        <source>sole</source>
        <translation>podešev</translation>
    </message>
    <message>
        <location filename="../widgets/texts.cpp" line="85" />
        <source>toe</source>
        <translation>špička</translation>
    </message>
    <message>
        <location filename="../widgets/texts.cpp" line="86" />
        <source>vamp</source>
        <translation>nárt</translation>
    </message>
    <message>
        <location filename="../widgets/texts.cpp" line="87" />
        <source>quarters</source>
        <translation>boky</translation>
    </message>
    <message>
        <location filename="../widgets/texts.cpp" line="88" />
        <source>heel</source>
        <translation>pata</translation>
    </message>
    <message>
        <location filename="../widgets/texts.cpp" line="100" />
        <source>about %1 s</source>
        <translation>asi %1 s</translation>
    </message>
    <message>
        <location filename="../widgets/texts.cpp" line="101" />
        <source>about %1 min</source>
        <translation>asi %1 min</translation>
    </message>
    <message>
        <location filename="../widgets/texts.cpp" line="102" />
        <source>about %1 min %2 s</source>
        <translation>asi %1 min %2 s</translation>
    </message>
    <message>
        <location filename="../widgets/texts.cpp" line="106" />
        <source>The arm's first target is shown in blue in the 3D view. Keep clear of the arm.</source>
        <translation>První cíl ramene je modře ve 3D pohledu. Nevstupujte do dosahu ramene.</translation>
    </message>
    <message>
        <location filename="../widgets/texts.cpp" line="108" />
        <source>Resume finding the shoe from touch %1 of %2? The brush stays still until the strokes.</source>
        <translation>Pokračovat v hledání boty od dotyku %1 z %2? Kartáč stojí až do tahů.</translation>
    </message>
    <message>
        <location filename="../widgets/texts.cpp" line="113" />
        <source>Resume from stroke %1 of %2 (%3)? The brush runs again, pressing %4 N.</source>
        <translation>Pokračovat od tahu %1 z %2 (%3)? Kartáč se znovu rozběhne, přítlak %4 N.</translation>
    </message>
    <message>
        <location filename="../widgets/texts.cpp" line="120" />
        <source>Find the shoe by touching it at %1 points, then brush it where it is: %2 strokes, %3, pressing %4 N, the brush running.</source>
        <translation>Najít botu dotykem v %1 bodech a pak ji kartáčovat tam, kde je: %2 tahů, %3, přítlak %4 N, kartáč běží.</translation>
    </message>
    <message>
        <location filename="../widgets/texts.cpp" line="127" />
        <source>Brush the shoe: %1 strokes, %2, pressing %3 N, the brush running.</source>
        <translation>Kartáčovat botu: počet tahů %1, %2, přítlak %3 N, kartáč běží.</translation>
    </message>
    <message>
        <location filename="../widgets/texts.cpp" line="145" />
        <source>across x = %1 mm</source>
        <translation>napříč x = %1 mm</translation>
    </message>
    <message>
        <location filename="../widgets/texts.cpp" line="146" />
        <source>toe front y = %1 mm</source>
        <translation>špička zepředu y = %1 mm</translation>
    </message>
    <message>
        <location filename="../widgets/texts.cpp" line="147" />
        <source>heel back y = %1 mm</source>
        <translation>pata zezadu y = %1 mm</translation>
    </message>
    <message>
        <location filename="../widgets/texts.cpp" line="148" />
        <source>%1, first half</source>
        <translation>%1, první polovina</translation>
    </message>
    <message>
        <location filename="../widgets/texts.cpp" line="149" />
        <source>%1, second half</source>
        <translation>%1, druhá polovina</translation>
    </message>
    <message>
        <location filename="../widgets/texts.cpp" line="152" />
        <source>touch: heel back</source>
        <translation>dotyk: pata zezadu</translation>
    </message>
    <message>
        <location filename="../widgets/texts.cpp" line="153" />
        <source>touch: side +y, behind</source>
        <translation>dotyk: bok +y, vzadu</translation>
    </message>
    <message>
        <location filename="../widgets/texts.cpp" line="154" />
        <source>touch: side +y, in front</source>
        <translation>dotyk: bok +y, vpředu</translation>
    </message>
    <message>
        <location filename="../widgets/texts.cpp" line="155" />
        <source>touch: top</source>
        <translation>dotyk: shora</translation>
    </message>
    <message>
        <location filename="../widgets/texts.cpp" line="156" />
        <source>touch: toe front</source>
        <translation>dotyk: špička zepředu</translation>
    </message>
    <message>
        <location filename="../widgets/texts.cpp" line="157" />
        <source>touch: side -y</source>
        <translation>dotyk: bok -y</translation>
    </message>
    <message>
        <location filename="../widgets/experiment_texts.cpp" line="9" />
        <source>Jacobian check</source>
        <translation>Ověření jakobiánu</translation>
    </message>
    <message>
        <location filename="../widgets/experiment_texts.cpp" line="10" />
        <source>Torque model error</source>
        <translation>Chyba modelu momentů</translation>
    </message>
    <message>
        <location filename="../widgets/experiment_texts.cpp" line="11" />
        <source>Joint step response</source>
        <translation>Odezva kloubu na skok</translation>
    </message>
    <message>
        <location filename="../widgets/experiment_texts.cpp" line="12" />
        <source>Simulated force</source>
        <translation>Simulovaná síla</translation>
    </message>
    <message>
        <location filename="../widgets/experiment_texts.cpp" line="13" />
        <source>Real force</source>
        <translation>Skutečná síla</translation>
    </message>
    <message>
        <location filename="../widgets/experiment_texts.cpp" line="14" />
        <source>Brush noise</source>
        <translation>Šum kartáče</translation>
    </message>
    <message>
        <location filename="../widgets/experiment_texts.cpp" line="20" />
        <source>Thesis 9.1: deflections x_d in steps along each axis through J⁺; the error of the measured deflection against |x_d|.</source>
        <translation>Práce 9.1: výchylky x_d po krocích podél každé osy přes J⁺; chyba změřené výchylky vůči |x_d|.</translation>
    </message>
    <message>
        <location filename="../widgets/experiment_texts.cpp" line="23" />
        <source>Thesis 9.2: trajectory T1 without a tool; τ_ext of each joint at rest and in motion, and its spectral peaks.</source>
        <translation>Práce 9.2: trajektorie T1 bez nástroje; τ_ext každého kloubu v klidu a v pohybu a jeho spektrální špičky.</translation>
    </message>
    <message>
        <location filename="../widgets/experiment_texts.cpp" line="26" />
        <source>Thesis 9.3: a 0.017 rad step of one joint at P1 and P2; rise and settling time, overshoot, oscillation, model order.</source>
        <translation>Práce 9.3: skok 0,017 rad jednoho kloubu v P1 a P2; doba náběhu a ustálení, překmit, kmitání, řád modelu.</translation>
    </message>
    <message>
        <location filename="../widgets/experiment_texts.cpp" line="29" />
        <source>Thesis 9.4: ±F simulated along each axis at P3, K = 1000 and 500 (halved gains), both modes; 63 % time constants.</source>
        <translation>Práce 9.4: ±F simulovaná podél každé osy v P3, K = 1000 a 500 (poloviční zesílení), oba režimy; časové konstanty 63 %.</translation>
    </message>
    <message>
        <location filename="../widgets/experiment_texts.cpp" line="32" />
        <source>Thesis 9.5: pushes on the flange along each axis, both ways (scripted on the simulated cell); the deflection following the wrench.</source>
        <translation>Práce 9.5: tlaky na přírubu podél každé osy, oběma směry (na simulované buňce podle skriptu); výchylka sledující sílu a moment.</translation>
    </message>
    <message>
        <location filename="../widgets/experiment_texts.cpp" line="35" />
        <source>Thesis 9.6: the brush motor on and off at P5; noise frequency, mean and deviation per axis, offset shift; then contact with the shoe.</source>
        <translation>Práce 9.6: motor kartáče zapnutý a vypnutý v P5; frekvence šumu, průměr a odchylka v každé ose, posun nulové úrovně; pak kontakt s botou.</translation>
    </message>
    <message>
        <location filename="../widgets/experiment_texts.cpp" line="45" />
        <source>Axes</source>
        <translation>Osy</translation>
    </message>
    <message>
        <location filename="../widgets/experiment_texts.cpp" line="46" />
        <source>Deflections [m]</source>
        <translation>Výchylky [m]</translation>
    </message>
    <message>
        <location filename="../widgets/experiment_texts.cpp" line="47" />
        <source>Controller mode</source>
        <translation>Režim regulátoru</translation>
    </message>
    <message>
        <location filename="../widgets/experiment_texts.cpp" line="48" />
        <source>Stiffness K [N/m]</source>
        <translation>Tuhost K [N/m]</translation>
    </message>
    <message>
        <location filename="../widgets/experiment_texts.cpp" line="49" />
        <source>Each level [s]</source>
        <translation>Každá úroveň [s]</translation>
    </message>
    <message>
        <location filename="../widgets/experiment_texts.cpp" line="50" />
        <source>Averaged [s]</source>
        <translation>Průměrováno [s]</translation>
    </message>
    <message>
        <location filename="../widgets/experiment_texts.cpp" line="51" />
        <source>Poses</source>
        <translation>Polohy</translation>
    </message>
    <message>
        <location filename="../widgets/experiment_texts.cpp" line="52" />
        <source>Joint</source>
        <translation>Kloub</translation>
    </message>
    <message>
        <location filename="../widgets/experiment_texts.cpp" line="53" />
        <source>Step [rad]</source>
        <translation>Skok [rad]</translation>
    </message>
    <message>
        <location filename="../widgets/experiment_texts.cpp" line="54" />
        <source>Before the step [s]</source>
        <translation>Před skokem [s]</translation>
    </message>
    <message>
        <location filename="../widgets/experiment_texts.cpp" line="55" />
        <source>After the step [s]</source>
        <translation>Po skoku [s]</translation>
    </message>
    <message>
        <location filename="../widgets/experiment_texts.cpp" line="56" />
        <source>Highest model order</source>
        <translation>Nejvyšší řád modelu</translation>
    </message>
    <message>
        <location filename="../widgets/experiment_texts.cpp" line="57" />
        <source>Push [N]</source>
        <translation>Tlak [N]</translation>
    </message>
    <message>
        <location filename="../widgets/experiment_texts.cpp" line="58" />
        <source>Rise and fall [s]</source>
        <translation>Náběh a doběh [s]</translation>
    </message>
    <message>
        <location filename="../widgets/experiment_texts.cpp" line="59" />
        <source>Push held [s]</source>
        <translation>Držení tlaku [s]</translation>
    </message>
    <message>
        <location filename="../widgets/experiment_texts.cpp" line="60" />
        <source>Between pushes [s]</source>
        <translation>Mezi tlaky [s]</translation>
    </message>
    <message>
        <location filename="../widgets/experiment_texts.cpp" line="61" />
        <source>Cases</source>
        <translation>Případy</translation>
    </message>
    <message>
        <location filename="../widgets/experiment_texts.cpp" line="62" />
        <source>Force [N]</source>
        <translation>Síla [N]</translation>
    </message>
    <message>
        <location filename="../widgets/experiment_texts.cpp" line="63" />
        <source>Before the first step [s]</source>
        <translation>Před prvním skokem [s]</translation>
    </message>
    <message>
        <location filename="../widgets/experiment_texts.cpp" line="64" />
        <source>Rests [rad]</source>
        <translation>Zastávky [rad]</translation>
    </message>
    <message>
        <location filename="../widgets/experiment_texts.cpp" line="65" />
        <source>Speed (fraction of v_max)</source>
        <translation>Rychlost (podíl v_max)</translation>
    </message>
    <message>
        <location filename="../widgets/experiment_texts.cpp" line="66" />
        <source>Each rest [s]</source>
        <translation>Každá zastávka [s]</translation>
    </message>
    <message>
        <location filename="../widgets/experiment_texts.cpp" line="67" />
        <source>Settling left out [s]</source>
        <translation>Vynechané ustalování [s]</translation>
    </message>
    <message>
        <location filename="../widgets/experiment_texts.cpp" line="68" />
        <source>Spectral peaks</source>
        <translation>Spektrální špičky</translation>
    </message>
    <message>
        <location filename="../widgets/experiment_texts.cpp" line="69" />
        <source>Motor on at [s]</source>
        <translation>Zapnutí motoru v [s]</translation>
    </message>
    <message>
        <location filename="../widgets/experiment_texts.cpp" line="70" />
        <source>Motor off at [s]</source>
        <translation>Vypnutí motoru v [s]</translation>
    </message>
    <message>
        <location filename="../widgets/experiment_texts.cpp" line="71" />
        <source>Recorded after off [s]</source>
        <translation>Záznam po vypnutí [s]</translation>
    </message>
    <message>
        <location filename="../widgets/experiment_texts.cpp" line="72" />
        <source>Spin-up left out [s]</source>
        <translation>Vynechaný rozběh [s]</translation>
    </message>
    <message>
        <location filename="../widgets/experiment_texts.cpp" line="73" />
        <source>Contact pose [rad]</source>
        <translation>Poloha kontaktu [rad]</translation>
    </message>
    <message>
        <location filename="../widgets/experiment_texts.cpp" line="74" />
        <source>On the shoe [s]</source>
        <translation>Na botě [s]</translation>
    </message>
    <message>
        <location filename="../widgets/experiment_texts.cpp" line="84" />
        <source>K of the translations (K_p scaled by K/1000)</source>
        <translation>K pro posuny (K_p škálováno poměrem K/1000)</translation>
    </message>
    <message>
        <location filename="../widgets/experiment_texts.cpp" line="89" />
        <source>the axes, in turn</source>
        <translation>osy, postupně</translation>
    </message>
    <message>
        <location filename="../widgets/experiment_texts.cpp" line="90" />
        <source>the steps of x_d along each axis [m]</source>
        <translation>kroky x_d podél každé osy [m]</translation>
    </message>
    <message>
        <location filename="../widgets/experiment_texts.cpp" line="91" />
        <source>the controller mode</source>
        <translation>režim regulátoru</translation>
    </message>
    <message>
        <location filename="../widgets/experiment_texts.cpp" line="92" />
        <source>K of the translations</source>
        <translation>K pro posuny</translation>
    </message>
    <message>
        <location filename="../widgets/experiment_texts.cpp" line="93" />
        <source>each level [s]</source>
        <translation>každá úroveň [s]</translation>
    </message>
    <message>
        <location filename="../widgets/experiment_texts.cpp" line="94" />
        <source>the last part of each level, averaged [s]</source>
        <translation>poslední část každé úrovně, zprůměrovaná [s]</translation>
    </message>
    <message>
        <location filename="../widgets/experiment_texts.cpp" line="95" />
        <source>the poses, in turn</source>
        <translation>polohy, postupně</translation>
    </message>
    <message>
        <location filename="../widgets/experiment_texts.cpp" line="96" />
        <source>the stepped joint, 1–7</source>
        <translation>kloub, který skočí, 1–7</translation>
    </message>
    <message>
        <location filename="../widgets/experiment_texts.cpp" line="97" />
        <source>the step: at most one period's travel at v_max</source>
        <translation>skok: nejvýš dráha jedné periody při v_max</translation>
    </message>
    <message>
        <location filename="../widgets/experiment_texts.cpp" line="98" />
        <source>holding before the step [s]</source>
        <translation>držení před skokem [s]</translation>
    </message>
    <message>
        <location filename="../widgets/experiment_texts.cpp" line="99" />
        <source>recorded after the step [s]</source>
        <translation>záznam po skoku [s]</translation>
    </message>
    <message>
        <location filename="../widgets/experiment_texts.cpp" line="100" />
        <source>the highest model order tried</source>
        <translation>nejvyšší zkoušený řád modelu</translation>
    </message>
    <message>
        <location filename="../widgets/experiment_texts.cpp" line="101" />
        <source>the scripted push's force [N]</source>
        <translation>síla tlaku podle skriptu [N]</translation>
    </message>
    <message>
        <location filename="../widgets/experiment_texts.cpp" line="102" />
        <source>the push's rise and fall [s]</source>
        <translation>náběh a doběh tlaku [s]</translation>
    </message>
    <message>
        <location filename="../widgets/experiment_texts.cpp" line="103" />
        <source>the push held [s]</source>
        <translation>doba držení tlaku [s]</translation>
    </message>
    <message>
        <location filename="../widgets/experiment_texts.cpp" line="104" />
        <source>released, between pushes [s]</source>
        <translation>uvolněno, mezi tlaky [s]</translation>
    </message>
    <message>
        <location filename="../widgets/experiment_texts.cpp" line="105" />
        <source>mode-K: translational stiffness K [N/m]; the thesis mode's K_p scaled by K/1000</source>
        <translation>režim-K: translační tuhost K [N/m]; K_p režimu thesis škálováno poměrem K/1000</translation>
    </message>
    <message>
        <location filename="../widgets/experiment_texts.cpp" line="106" />
        <source>the simulated force [N]</source>
        <translation>simulovaná síla [N]</translation>
    </message>
    <message>
        <location filename="../widgets/experiment_texts.cpp" line="107" />
        <source>before the first step [s]</source>
        <translation>před prvním skokem [s]</translation>
    </message>
    <message>
        <location filename="../widgets/experiment_texts.cpp" line="108" />
        <source>T1's rests, 7 joints each, in order</source>
        <translation>zastávky trajektorie T1, po 7 kloubech, v pořadí</translation>
    </message>
    <message>
        <location filename="../widgets/experiment_texts.cpp" line="109" />
        <source>of v_max, every move</source>
        <translation>podíl v_max, při každém pohybu</translation>
    </message>
    <message>
        <location filename="../widgets/experiment_texts.cpp" line="110" />
        <source>each rest [s]</source>
        <translation>každá zastávka [s]</translation>
    </message>
    <message>
        <location filename="../widgets/experiment_texts.cpp" line="111" />
        <source>left out of the rest statistics after arriving [s]</source>
        <translation>po příjezdu vynecháno ze statistiky zastávky [s]</translation>
    </message>
    <message>
        <location filename="../widgets/experiment_texts.cpp" line="112" />
        <source>spectral peaks reported per joint</source>
        <translation>počet hlášených spektrálních špiček na kloub</translation>
    </message>
    <message>
        <location filename="../widgets/experiment_texts.cpp" line="113" />
        <source>motor on at [s]</source>
        <translation>zapnutí motoru v čase [s]</translation>
    </message>
    <message>
        <location filename="../widgets/experiment_texts.cpp" line="114" />
        <source>motor off at [s], after on_s + 1</source>
        <translation>vypnutí motoru v čase [s], nejdříve on_s + 1</translation>
    </message>
    <message>
        <location filename="../widgets/experiment_texts.cpp" line="115" />
        <source>recorded after switching off [s]</source>
        <translation>záznam po vypnutí [s]</translation>
    </message>
    <message>
        <location filename="../widgets/experiment_texts.cpp" line="116" />
        <source>left out after switching on [s]</source>
        <translation>vynecháno po zapnutí [s]</translation>
    </message>
    <message>
        <location filename="../widgets/experiment_texts.cpp" line="117" />
        <source>the brush on the shoe's vamp</source>
        <translation>kartáč na nártu boty</translation>
    </message>
    <message>
        <location filename="../widgets/experiment_texts.cpp" line="118" />
        <source>the brush running on the shoe [s]; 0 skips the contact</source>
        <translation>kartáč běží na botě [s]; 0 kontakt vynechá</translation>
    </message>
    <message>
        <location filename="../widgets/link_texts.cpp" line="12" />
        <source>KUKA FRI client (version to be detected)</source>
        <translation>klient KUKA FRI (verze se teprve zjistí)</translation>
    </message>
    <message>
        <location filename="../widgets/link_texts.cpp" line="13" />
        <source>KUKA FRI %1 client (detected from %2)</source>
        <translation>klient KUKA FRI %1 (zjištěno z %2)</translation>
    </message>
    <message>
        <location filename="../widgets/link_texts.cpp" line="15" />
        <source>KUKA FRI %1 client</source>
        <translation>klient KUKA FRI %1</translation>
    </message>
    <message>
        <location filename="../widgets/link_texts.cpp" line="16" />
        <source>%1 on port %2</source>
        <translation>%1 na portu %2</translation>
    </message>
    <message>
        <location filename="../widgets/link_texts.cpp" line="19" />
        <source>, controller %1 (no session yet)</source>
        <translation>, řídicí jednotka %1 (zatím bez relace)</translation>
    </message>
    <message>
        <location filename="../widgets/link_texts.cpp" line="20" />
        <source>, controller %1</source>
        <translation>, řídicí jednotka %1</translation>
    </message>
    <message>
        <location filename="../widgets/link_texts.cpp" line="35" />
        <source>1 datagram from %1</source>
        <translation>1 datagram z %1</translation>
    </message>
    <message>
        <location filename="../widgets/link_texts.cpp" line="35" />
        <source>%1 datagrams from %2</source>
        <translation>datagramy z %2: %1</translation>
    </message>
    <message>
        <location filename="../widgets/link_texts.cpp" line="40" />
        <source> (and other ports)</source>
        <translation> (i z dalších portů)</translation>
    </message>
    <message>
        <location filename="../widgets/link_texts.cpp" line="42" />
        <source>FRI 1.15 or 2.7</source>
        <translation>FRI 1.15 nebo 2.7</translation>
    </message>
    <message>
        <location filename="../widgets/link_texts.cpp" line="52" />
        <source>none an %1 monitoring message</source>
        <translation>žádný není monitorovací zprávou %1</translation>
    </message>
    <message>
        <location filename="../widgets/link_texts.cpp" line="53" />
        <source>%1 not an %2 monitoring message</source>
        <translation>%1 z nich není monitorovací zprávou %2</translation>
    </message>
    <message>
        <location filename="../widgets/link_texts.cpp" line="54" />
        <source>all decodable as both 1.15 and 2.7 (none taken)</source>
        <translation>všechny čitelné jako 1.15 i 2.7 (žádný nepřijat)</translation>
    </message>
    <message>
        <location filename="../widgets/link_texts.cpp" line="55" />
        <source>%1 decodable as both 1.15 and 2.7 (not taken)</source>
        <translation>%1 z nich čitelných jako 1.15 i 2.7 (nepřijaty)</translation>
    </message>
    <message>
        <location filename="../widgets/link_texts.cpp" line="56" />
        <source>all without connectionInfo</source>
        <translation>všechny bez connectionInfo</translation>
    </message>
    <message>
        <location filename="../widgets/link_texts.cpp" line="56" />
        <source>%1 without connectionInfo</source>
        <translation>%1 z nich bez connectionInfo</translation>
    </message>
    <message>
        <location filename="../widgets/link_texts.cpp" line="57" />
        <source>all IDLE (the controller's FRI session has not started)</source>
        <translation>všechny IDLE (relace FRI řídicí jednotky nezačala)</translation>
    </message>
    <message>
        <location filename="../widgets/link_texts.cpp" line="57" />
        <source>%1 IDLE before a session</source>
        <translation>%1 z nich IDLE před relací</translation>
    </message>
    <message>
        <location filename="../widgets/link_texts.cpp" line="60" />
        <source>they look like FRI 2.7 (length + CRC-32 framing)</source>
        <translation>vypadají jako FRI 2.7 (rámec s délkou a CRC-32)</translation>
    </message>
    <message>
        <location filename="../widgets/link_texts.cpp" line="61" />
        <source>%1 of them look like FRI 2.7 (length + CRC-32 framing)</source>
        <translation>%1 z nich vypadá jako FRI 2.7 (rámec s délkou a CRC-32)</translation>
    </message>
    <message>
        <location filename="../widgets/link_texts.cpp" line="62" />
        <source>they decode as FRI 1.15 (bare protobuf, no framing)</source>
        <translation>dekódují se jako FRI 1.15 (čistý protobuf bez rámce)</translation>
    </message>
    <message>
        <location filename="../widgets/link_texts.cpp" line="63" />
        <source>%1 of them decode as FRI 1.15 (bare protobuf, no framing)</source>
        <translation>%1 z nich se dekóduje jako FRI 1.15 (čistý protobuf bez rámce)</translation>
    </message>
    <message>
        <location filename="../widgets/link_texts.cpp" line="65" />
        <source>: try --fri %1 or --fri auto</source>
        <translation>: zkuste --fri %1 nebo --fri auto</translation>
    </message>
    <message>
        <location filename="../widgets/link_texts.cpp" line="73" />
        <source> refused: not the session's controller %1</source>
        <translation> — odmítnuto, nepochází od řídicí jednotky relace %1</translation>
    </message>
    <message>
        <location filename="../widgets/link_texts.cpp" line="74" />
        <source> refused: not the controller %1</source>
        <translation> — odmítnuto, nepochází od řídicí jednotky %1</translation>
    </message>
    <message>
        <location filename="../widgets/run_texts.cpp" line="32" />
        <source>a stop is latched (emergency stop or drives off): release and reset it first</source>
        <translation>zastavení je zablokováno (nouzové zastavení nebo vypnuté pohony): nejprve je uvolněte a resetujte</translation>
    </message>
    <message>
        <location filename="../widgets/run_texts.cpp" line="33" />
        <source>a stop is latched (%1): acknowledge it first</source>
        <translation>zastavení je zablokováno (%1): nejprve je potvrďte</translation>
    </message>
    <message>
        <location filename="../widgets/run_texts.cpp" line="34" />
        <source>no one to confirm it (a move must be confirmed before the robot moves)</source>
        <translation>není, kdo by to potvrdil (pohyb musí být potvrzen dřív, než se robot pohne)</translation>
    </message>
    <message>
        <location filename="../widgets/run_texts.cpp" line="35" />
        <source>not confirmed</source>
        <translation>nepotvrzeno</translation>
    </message>
    <message>
        <location filename="../widgets/run_texts.cpp" line="36" />
        <source>a stop was latched while the question was open: %1</source>
        <translation>během otevřeného dotazu se zablokovalo zastavení: %1</translation>
    </message>
    <message>
        <location filename="../widgets/run_texts.cpp" line="37" />
        <source>aborted by the operator</source>
        <translation>přerušeno obsluhou</translation>
    </message>
    <message>
        <location filename="../widgets/run_texts.cpp" line="38" />
        <source>the link ended: %1</source>
        <translation>spojení s robotem skončilo: %1</translation>
    </message>
    <message>
        <location filename="../widgets/run_texts.cpp" line="39" />
        <source>link ended: %1</source>
        <translation>spojení s robotem skončilo: %1</translation>
    </message>
    <message>
        <location filename="../widgets/run_texts.cpp" line="40" />
        <source>stopped: %1</source>
        <translation>zastaveno: %1</translation>
    </message>
    <message>
        <location filename="../widgets/run_texts.cpp" line="41" />
        <source>cannot record: %1</source>
        <translation>nelze nahrávat: %1</translation>
    </message>
    <message>
        <location filename="../widgets/run_texts.cpp" line="42" />
        <source>recording failed: %1</source>
        <translation>nahrávání selhalo: %1</translation>
    </message>
    <message>
        <location filename="../widgets/run_texts.cpp" line="43" />
        <source>settings: %1</source>
        <translation>nastavení regulátoru není platné: %1</translation>
    </message>
    <message>
        <location filename="../widgets/run_texts.cpp" line="44" />
        <source>settings refused: %1</source>
        <translation>regulátor nastavení odmítl: %1</translation>
    </message>
    <message>
        <location filename="../widgets/run_texts.cpp" line="45" />
        <source>move refused: %1</source>
        <translation>pohyb odmítnut: %1</translation>
    </message>
    <message>
        <location filename="../widgets/run_texts.cpp" line="46" />
        <source>motion refused: %1</source>
        <translation>pohyb odmítnut: %1</translation>
    </message>
    <message>
        <location filename="../widgets/run_texts.cpp" line="47" />
        <source>the plan has no strokes</source>
        <translation>plán nemá žádné tahy</translation>
    </message>
    <message>
        <location filename="../widgets/run_texts.cpp" line="48" />
        <source>the plan was made for another period</source>
        <translation>plán byl vytvořen pro jinou periodu řízení</translation>
    </message>
    <message>
        <location filename="../widgets/run_texts.cpp" line="49" />
        <source>cleaning settings: %1</source>
        <translation>nastavení čištění není platné: %1</translation>
    </message>
    <message>
        <location filename="../widgets/run_texts.cpp" line="50" />
        <source>controller: %1</source>
        <translation>regulátor pro čištění není platný: %1</translation>
    </message>
    <message>
        <location filename="../widgets/run_texts.cpp" line="51" />
        <source>not resumed: %1</source>
        <translation>nepokračovalo se: %1</translation>
    </message>
    <message>
        <location filename="../widgets/run_texts.cpp" line="52" />
        <source>the shoe was not found where its description has it: %1</source>
        <translation>bota nebyla nalezena tam, kde ji uvádí její popis: %1</translation>
    </message>
    <message>
        <location filename="../widgets/run_texts.cpp" line="53" />
        <source>ended</source>
        <translation>ukončeno</translation>
    </message>
    <message>
        <location filename="../widgets/run_texts.cpp" line="54" />
        <source>refused: a stop is latched (%1): acknowledge first</source>
        <translation>odmítnuto: zastavení je zablokováno (%1): nejprve je potvrďte</translation>
    </message>
    <message>
        <location filename="../widgets/run_texts.cpp" line="56" />
        <source>the move to pose %1: %2</source>
        <translation>přesun do polohy %1: %2</translation>
    </message>
    <message>
        <location filename="../widgets/run_texts.cpp" line="57" />
        <source>the arm did not come to rest at pose %1</source>
        <translation>rameno se v poloze %1 neustálilo</translation>
    </message>
    <message>
        <location filename="../widgets/run_texts.cpp" line="59" />
        <source>pose %1 was disturbed in %2 recordings in a row (its force changed by up to %3 N)</source>
        <translation>poloha %1 byla rušena v %2 záznamech po sobě (síla se změnila až o %3 N)</translation>
    </message>
    <message>
        <location filename="../widgets/run_texts.cpp" line="63" />
        <source>timed out</source>
        <translation>vypršel časový limit</translation>
    </message>
    <message>
        <location filename="../widgets/run_texts.cpp" line="71" />
        <source>moving to the start pose</source>
        <translation>přesun do výchozí polohy</translation>
    </message>
    <message>
        <location filename="../widgets/run_texts.cpp" line="72" />
        <source>running</source>
        <translation>probíhá</translation>
    </message>
    <message>
        <location filename="../widgets/run_texts.cpp" line="73" />
        <source>plots</source>
        <translation>kreslení grafů</translation>
    </message>
    <message>
        <location filename="../widgets/run_texts.cpp" line="74" />
        <source>motor off</source>
        <translation>motor kartáče vypnut</translation>
    </message>
    <message>
        <location filename="../widgets/run_texts.cpp" line="75" />
        <source>motor on</source>
        <translation>motor kartáče zapnut</translation>
    </message>
    <message>
        <location filename="../widgets/run_texts.cpp" line="76" />
        <source>onto the shoe</source>
        <translation>přesun na botu</translation>
    </message>
    <message>
        <location filename="../widgets/run_texts.cpp" line="77" />
        <source>brushing the shoe</source>
        <translation>kartáčování boty</translation>
    </message>
    <message>
        <location filename="../widgets/run_texts.cpp" line="78" />
        <source>axis %1</source>
        <translation>osa %1</translation>
    </message>
    <message>
        <location filename="../widgets/run_texts.cpp" line="79" />
        <source>to %1</source>
        <translation>přesun do %1</translation>
    </message>
    <message>
        <location filename="../widgets/run_texts.cpp" line="81" />
        <source>push the flange along %1</source>
        <translation>zatlačte na přírubu ve směru %1</translation>
    </message>
    <message>
        <location filename="../widgets/run_texts.cpp" line="82" />
        <source>case %1, axis %2</source>
        <translation>případ %1, osa %2</translation>
    </message>
    <message>
        <location filename="../widgets/run_texts.cpp" line="83" />
        <source>T1: move %1</source>
        <translation>trajektorie T1: přesun %1</translation>
    </message>
    <message>
        <location filename="../widgets/run_texts.cpp" line="94" />
        <source>the parameters file: %1</source>
        <translation>soubor parametrů: %1</translation>
    </message>
    <message>
        <location filename="../widgets/run_texts.cpp" line="95" />
        <source>expected key=value, got '%1'</source>
        <translation>očekáváno klíč=hodnota, zadáno „%1“</translation>
    </message>
    <message>
        <location filename="../widgets/run_texts.cpp" line="96" />
        <source>unknown parameter (expected one of: %1)</source>
        <translation>neznámý parametr (očekáván jeden z: %1)</translation>
    </message>
    <message>
        <location filename="../widgets/run_texts.cpp" line="97" />
        <source>expected one value, not a list</source>
        <translation>očekávána jedna hodnota, ne seznam</translation>
    </message>
    <message>
        <location filename="../widgets/run_texts.cpp" line="98" />
        <source>expected at least one value</source>
        <translation>očekávána alespoň jedna hodnota</translation>
    </message>
    <message>
        <location filename="../widgets/run_texts.cpp" line="100" />
        <source>expected a multiple of %1 values, got %2</source>
        <translation>očekáván násobek %1 hodnot, zadáno %2</translation>
    </message>
    <message>
        <location filename="../widgets/run_texts.cpp" line="102" />
        <source>expected a finite number, got '%1'</source>
        <translation>očekáváno konečné číslo, zadáno „%1“</translation>
    </message>
    <message>
        <location filename="../widgets/run_texts.cpp" line="104" />
        <source>must be within [%1, %2], got %3</source>
        <translation>musí být v rozsahu %1 až %2, zadáno %3</translation>
    </message>
    <message>
        <location filename="../widgets/run_texts.cpp" line="106" />
        <source>expected a non-empty text</source>
        <translation>očekáván neprázdný text</translation>
    </message>
    <message>
        <location filename="../widgets/run_texts.cpp" line="107" />
        <source>expected one of %1, got '%2'</source>
        <translation>očekáváno jedno z %1, zadáno „%2“</translation>
    </message>
    <message>
        <location filename="../widgets/run_texts.cpp" line="118" />
        <source>Run %1 (thesis %2), moving the robot to its start pose first; the robot moves under the procedure's control.</source>
        <translation>Spustí se %1 (práce %2): robot se nejprve přesune do výchozí polohy a pak se pohybuje podle procedury.</translation>
    </message>
    <message>
        <location filename="../widgets/run_texts.cpp" line="121" />
        <source>Run %1 (thesis %2); the robot moves under the procedure's control.</source>
        <translation>Spustí se %1 (práce %2): robot se pohybuje podle procedury.</translation>
    </message>
    <message>
        <location filename="../widgets/check_texts.cpp" line="12" />
        <source>Start the FRI application on the smartPAD with this PC as its client (IP and port), then check again.</source>
        <translation>Spusťte na smartPADu aplikaci FRI s tímto počítačem jako klientem (IP adresa a port) a pak kontrolu zopakujte.</translation>
    </message>
    <message>
        <location filename="../widgets/check_texts.cpp" line="14" />
        <source>Check the FRI configuration (setSendPeriodMilliSec) of the robot application.</source>
        <translation>Zkontrolujte konfiguraci FRI (setSendPeriodMilliSec) v aplikaci robota.</translation>
    </message>
    <message>
        <location filename="../widgets/check_texts.cpp" line="16" />
        <source>Set sendPeriod × receiveMultiplier in the robot application to a period the controller settings allow, or correct the settings.</source>
        <translation>Nastavte v aplikaci robota sendPeriod × receiveMultiplier na periodu, kterou nastavení regulátoru dovoluje, nebo nastavení opravte.</translation>
    </message>
    <message>
        <location filename="../widgets/check_texts.cpp" line="18" />
        <source>Look at the smartPAD's FRI messages; a session that ends by itself cannot be commanded.</source>
        <translation>Podívejte se na hlášení FRI na smartPADu; relaci, která sama končí, nelze řídit.</translation>
    </message>
    <message>
        <location filename="../widgets/check_texts.cpp" line="20" />
        <source>Check the network between this PC and the controller (a direct cable, no switch under load) and this PC's load.</source>
        <translation>Zkontrolujte síť mezi tímto počítačem a řídicí jednotkou (přímý kabel, žádný vytížený switch) a vytížení tohoto počítače.</translation>
    </message>
    <message>
        <location filename="../widgets/check_texts.cpp" line="22" />
        <source>Replies were missing: look at this PC's load and the network; run the check again.</source>
        <translation>Chyběly odpovědi: zkontrolujte vytížení tohoto počítače a síť a spusťte kontrolu znovu.</translation>
    </message>
    <message>
        <location filename="../widgets/check_texts.cpp" line="24" />
        <source>Run the check on an idle PC, with the real-time priority allowed (ulimit -r), on a direct cable.</source>
        <translation>Spusťte kontrolu na nevytíženém počítači s povolenou prioritou reálného času (ulimit -r) a na přímém kabelu.</translation>
    </message>
    <message>
        <location filename="../widgets/check_texts.cpp" line="26" />
        <source>Run the check while the robot application holds its position (positionHold).</source>
        <translation>Spusťte kontrolu, zatímco aplikace robota drží polohu (positionHold).</translation>
    </message>
    <message>
        <location filename="../widgets/check_texts.cpp" line="28" />
        <source>Release the stop and acknowledge it on the smartPAD before commanding.</source>
        <translation>Před řízením zastavení uvolněte a potvrďte je na smartPADu.</translation>
    </message>
    <message>
        <location filename="../widgets/check_texts.cpp" line="30" />
        <source>Check the robot application's FRI configuration.</source>
        <translation>Zkontrolujte konfiguraci FRI v aplikaci robota.</translation>
    </message>
    <message>
        <location filename="../widgets/check_texts.cpp" line="32" />
        <source>Keep the mode selector in one position while the cell runs.</source>
        <translation>Během provozu buňky nechte přepínač režimů v jedné poloze.</translation>
    </message>
    <message>
        <location filename="../widgets/check_texts.cpp" line="34" />
        <source>Switch to AUT for the cell's runs (T1 is fine for a first careful motion).</source>
        <translation>Pro provoz buňky přepněte do AUT (pro první opatrný pohyb stačí T1).</translation>
    </message>
    <message>
        <location filename="../widgets/check_texts.cpp" line="36" />
        <source>Switch the drives on (the robot application's motion enables them) and check again.</source>
        <translation>Zapněte pohony (zapne je pohyb aplikace robota) a kontrolu zopakujte.</translation>
    </message>
    <message>
        <location filename="../widgets/check_texts.cpp" line="38" />
        <source>Use positionHold with a PositionControlMode (or JointImpedanceControlMode) in the robot application.</source>
        <translation>V aplikaci robota použijte positionHold s PositionControlMode (nebo JointImpedanceControlMode).</translation>
    </message>
    <message>
        <location filename="../widgets/check_texts.cpp" line="40" />
        <source>Move the robot away from the limit on the smartPAD (or with the console's limit recovery).</source>
        <translation>Odjeďte robotem od meze pomocí smartPADu (nebo funkcí konzole pro návrat od meze).</translation>
    </message>
    <message>
        <location filename="../widgets/check_texts.cpp" line="42" />
        <source>Start from a pose farther from the limits (the cell's P3).</source>
        <translation>Začněte z polohy dál od mezí (poloha P3 buňky).</translation>
    </message>
    <message>
        <location filename="../widgets/check_texts.cpp" line="44" />
        <source>Add EStop.SmartPad, EStop.ExternalA/B and EStop.Partner to the FRI I/O configuration.</source>
        <translation>Přidejte EStop.SmartPad, EStop.ExternalA/B a EStop.Partner do konfigurace I/O pro FRI.</translation>
    </message>
    <message>
        <location filename="../widgets/check_texts.cpp" line="46" />
        <source>Release it (or fit the partner jumper plug) and acknowledge on the smartPAD.</source>
        <translation>Uvolněte je (nebo zasuňte propojku partnera) a potvrďte na smartPADu.</translation>
    </message>
    <message>
        <location filename="../widgets/check_texts.cpp" line="48" />
        <source>Add IOBox.Terminals to the FRI I/O configuration.</source>
        <translation>Přidejte IOBox.Terminals do konfigurace I/O pro FRI.</translation>
    </message>
    <message>
        <location filename="../widgets/check_texts.cpp" line="50" />
        <source>Check the I/O box's wiring against io/io-box.yaml of the resources (resources/ in the source tree, /usr/share/capek/ installed).</source>
        <translation>Zkontrolujte zapojení I/O boxu podle io/io-box.yaml mezi zdroji (resources/ ve zdrojovém stromu, /usr/share/capek/ po instalaci).</translation>
    </message>
    <message>
        <location filename="../widgets/check_texts.cpp" line="52" />
        <source>Switch the brush output off on the smartPAD.</source>
        <translation>Vypněte na smartPADu výstup kartáče.</translation>
    </message>
    <message>
        <location filename="../widgets/check_texts.cpp" line="54" />
        <source>Check the controller's time synchronisation (NTP) and its load; compare the smartPAD's FRI jitter.</source>
        <translation>Zkontrolujte synchronizaci času řídicí jednotky (NTP) a její vytížení; porovnejte s kolísáním FRI na smartPADu.</translation>
    </message>
    <message>
        <location filename="../widgets/check_texts.cpp" line="56" />
        <source>Check which tool is mounted, or run `capek calibrate --tool %1 --out FILE --robot HOST` and use the calibrated file.</source>
        <translation>Zkontrolujte, který nástroj je namontován, nebo spusťte `capek calibrate --tool %1 --out FILE --robot HOST` a použijte zkalibrovaný soubor.</translation>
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
        <location filename="../widgets/brush_panel.cpp" line="42" />
        <location filename="../widgets/brush_panel.cpp" line="71" />
        <source>Brush motor</source>
        <translation>Motor kartáče</translation>
    </message>
    <message>
        <location filename="../widgets/brush_panel.cpp" line="43" />
        <source>Start the brush motor? It runs until you switch it off (or a stop switches it off); the arm does not move. Keep clear of the brush.</source>
        <translation>Spustit motor kartáče? Poběží, dokud ho nevypnete (nebo ho nevypne zastavení); rameno se nepohne. Nepřibližujte se ke kartáči.</translation>
    </message>
    <message>
        <location filename="../widgets/brush_panel.cpp" line="52" />
        <source>Refused: %1</source>
        <translation>Odmítnuto: %1</translation>
    </message>
    <message>
        <location filename="../widgets/brush_panel.cpp" line="72" />
        <source>The brush motor's output on the robot; switching on asks first and is refused while stopped</source>
        <translation>Výstup motoru kartáče na robotu; před zapnutím se konzole zeptá a při zastavení zapnutí odmítne</translation>
    </message>
    <message>
        <location filename="../widgets/brush_panel.cpp" line="73" />
        <source>What the console asks of the output</source>
        <translation>Co konzole na výstupu požaduje</translation>
    </message>
    <message>
        <location filename="../widgets/brush_panel.cpp" line="74" />
        <source>What the robot reports on the output</source>
        <translation>Co robot na výstupu hlásí</translation>
    </message>
    <message>
        <location filename="../widgets/brush_panel.cpp" line="75" />
        <source>From the strongest line of the force spectrum: the brush's unbalance shakes fx</source>
        <translation>Z nejsilnější čáry spektra síly: nevyváženost kartáče rozkmitává fx</translation>
    </message>
    <message>
        <location filename="../widgets/brush_panel.cpp" line="76" />
        <source>The spread of the measured fx over the last 2 s</source>
        <translation>Rozptyl změřené fx za poslední 2 s</translation>
    </message>
    <message>
        <location filename="../widgets/brush_panel.cpp" line="77" />
        <source>The loop's notch filter on the wrench, at the brush's frequency</source>
        <translation>Pásmová zádrž smyčky na síle a momentu, na frekvenci kartáče</translation>
    </message>
    <message>
        <location filename="../widgets/brush_panel.cpp" line="78" />
        <source>The simulation's own rotor speed, to compare the estimate with</source>
        <translation>Skutečné otáčky rotoru v simulaci, pro srovnání s odhadem</translation>
    </message>
    <message>
        <location filename="../widgets/brush_panel.cpp" line="91" />
        <source>Speed from the force spectrum: —</source>
        <translation>Otáčky ze spektra síly: —</translation>
    </message>
    <message>
        <location filename="../widgets/brush_panel.cpp" line="92" />
        <source>Force noise: —</source>
        <translation>Šum síly: —</translation>
    </message>
    <message>
        <location filename="../widgets/brush_panel.cpp" line="103" />
        <source>Speed from the force spectrum: %1 rpm (%2 Hz, %3 N)</source>
        <translation>Otáčky ze spektra síly: %1 ot/min (%2 Hz, %3 N)</translation>
    </message>
    <message>
        <location filename="../widgets/brush_panel.cpp" line="108" />
        <source>Speed from the force spectrum: no brush line</source>
        <translation>Otáčky ze spektra síly: kartáč ve spektru není</translation>
    </message>
    <message>
        <location filename="../widgets/brush_panel.cpp" line="109" />
        <source>Force noise (fx, σ over 2 s): %1 N</source>
        <translation>Šum síly (fx, σ za 2 s): %1 N</translation>
    </message>
    <message>
        <location filename="../widgets/brush_panel.cpp" line="115" />
        <source>Switch brush OFF</source>
        <translation>Vypnout kartáč</translation>
    </message>
    <message>
        <location filename="../widgets/brush_panel.cpp" line="115" />
        <source>Switch brush ON…</source>
        <translation>Zapnout kartáč…</translation>
    </message>
    <message>
        <location filename="../widgets/brush_panel.cpp" line="119" />
        <source>Commanded output: %1</source>
        <translation>Povelový výstup: %1</translation>
    </message>
    <message>
        <location filename="../widgets/brush_panel.cpp" line="119" />
        <location filename="../widgets/brush_panel.cpp" line="120" />
        <source>on</source>
        <translation>zap.</translation>
    </message>
    <message>
        <location filename="../widgets/brush_panel.cpp" line="119" />
        <location filename="../widgets/brush_panel.cpp" line="120" />
        <source>off</source>
        <translation>vyp.</translation>
    </message>
    <message>
        <location filename="../widgets/brush_panel.cpp" line="120" />
        <source>Reported by the robot: %1</source>
        <translation>Hlášeno robotem: %1</translation>
    </message>
    <message>
        <location filename="../widgets/brush_panel.cpp" line="125" />
        <source>stated delay %1 ms</source>
        <translation>udávané zpoždění %1 ms</translation>
    </message>
    <message>
        <location filename="../widgets/brush_panel.cpp" line="127" />
        <source>Notch filter: — (the console's loop is not running)</source>
        <translation>Pásmová zádrž: — (smyčka konzole neběží)</translation>
    </message>
    <message>
        <location filename="../widgets/brush_panel.cpp" line="129" />
        <source>Notch filter: inactive (brush off or notch disabled); centre %1 Hz, %2</source>
        <translation>Pásmová zádrž: neaktivní (kartáč vypnut nebo zádrž zakázána); střed %1 Hz, %2</translation>
    </message>
    <message>
        <location filename="../widgets/brush_panel.cpp" line="133" />
        <source>Notch filter: active at %1 Hz, tracking the brush at %2 Hz (%3 N); %4</source>
        <translation>Pásmová zádrž: aktivní na %1 Hz, sleduje kartáč na %2 Hz (%3 N); %4</translation>
    </message>
    <message>
        <location filename="../widgets/brush_panel.cpp" line="139" />
        <source>Notch filter: active at %1 Hz, brush frequency not tracked yet; %2</source>
        <translation>Pásmová zádrž: aktivní na %1 Hz, frekvence kartáče zatím nesledována; %2</translation>
    </message>
    <message>
        <location filename="../widgets/brush_panel.cpp" line="142" />
        <source>Simulated rotor speed (for comparison): %1 rpm</source>
        <translation>Simulované otáčky rotoru (pro srovnání): %1 ot/min</translation>
    </message>
</context>
<context>
    <name>capek::console::CalibrationWizard</name>
    <message>
        <location filename="../widgets/calibration_wizard.cpp" line="155" />
        <source>Baseline file</source>
        <translation>Soubor referenčního měření</translation>
    </message>
    <message>
        <location filename="../widgets/calibration_wizard.cpp" line="156" />
        <source>Calibration baselines (*.json)</source>
        <translation>Referenční měření kalibrace (*.json)</translation>
    </message>
    <message>
        <location filename="../widgets/calibration_wizard.cpp" line="242" />
        <source>Tool calibration</source>
        <translation>Kalibrace nástroje</translation>
    </message>
    <message>
        <location filename="../widgets/calibration_wizard.cpp" line="243" />
        <source>Start</source>
        <translation>Spustit</translation>
    </message>
    <message>
        <location filename="../widgets/calibration_wizard.cpp" line="245" />
        <source>&lt; Back</source>
        <translation>&lt; Zpět</translation>
    </message>
    <message>
        <location filename="../widgets/calibration_wizard.cpp" line="246" />
        <source>Next &gt;</source>
        <translation>Další &gt;</translation>
    </message>
    <message>
        <location filename="../widgets/calibration_wizard.cpp" line="247" />
        <source>Finish</source>
        <translation>Dokončit</translation>
    </message>
    <message>
        <location filename="../widgets/calibration_wizard.cpp" line="249" />
        <source>Cancel</source>
        <translation>Zrušit</translation>
    </message>
    <message>
        <location filename="../widgets/calibration_wizard.cpp" line="249" />
        <location filename="../widgets/calibration_wizard.cpp" line="397" />
        <location filename="../widgets/calibration_wizard.cpp" line="497" />
        <source>Close</source>
        <translation>Zavřít</translation>
    </message>
    <message>
        <location filename="../widgets/calibration_wizard.cpp" line="250" />
        <source>Calibrate the tool's weight</source>
        <translation>Kalibrace hmotnosti nástroje</translation>
    </message>
    <message>
        <location filename="../widgets/calibration_wizard.cpp" line="251" />
        <source>Mass, centre of mass and wrench offset from the wrench at still poses</source>
        <translation>Hmotnost, těžiště a offset silového vektoru z měření v klidových polohách</translation>
    </message>
    <message>
        <location filename="../widgets/calibration_wizard.cpp" line="252" />
        <source>Poses:</source>
        <translation>Polohy:</translation>
    </message>
    <message>
        <location filename="../widgets/calibration_wizard.cpp" line="253" />
        <source>Brush motor:</source>
        <translation>Motor kartáče:</translation>
    </message>
    <message>
        <location filename="../widgets/calibration_wizard.cpp" line="254" />
        <source>off (the weight only)</source>
        <translation>vypnutý (jen hmotnost)</translation>
    </message>
    <message>
        <location filename="../widgets/calibration_wizard.cpp" line="255" />
        <source>on (needs a baseline)</source>
        <translation>zapnutý (vyžaduje referenční měření)</translation>
    </message>
    <message>
        <location filename="../widgets/calibration_wizard.cpp" line="256" />
        <source>off, then on (the weight and the motor's shift)</source>
        <translation>vypnutý, pak zapnutý (hmotnost i posun od motoru)</translation>
    </message>
    <message>
        <location filename="../widgets/calibration_wizard.cpp" line="257" />
        <source>Baseline (optional):</source>
        <translation>Referenční měření (volitelné):</translation>
    </message>
    <message>
        <location filename="../widgets/calibration_wizard.cpp" line="258" />
        <source>a file from capek calibrate --mount none</source>
        <translation>soubor z capek calibrate --mount none</translation>
    </message>
    <message>
        <location filename="../widgets/calibration_wizard.cpp" line="259" />
        <source>Browse…</source>
        <translation>Procházet…</translation>
    </message>
    <message>
        <location filename="../widgets/calibration_wizard.cpp" line="260" />
        <source>Keep the current tool's flange part; the rest is the brush motor</source>
        <translation>Ponechat přírubu současného nástroje; zbytek je motor kartáče</translation>
    </message>
    <message>
        <location filename="../widgets/calibration_wizard.cpp" line="261" />
        <source>Calibrating</source>
        <translation>Kalibrace probíhá</translation>
    </message>
    <message>
        <location filename="../widgets/calibration_wizard.cpp" line="262" />
        <source>Every move is confirmed first; the estimate appears from the sixth pose</source>
        <translation>Každý pohyb se nejprve potvrzuje; odhad se objeví od šesté polohy</translation>
    </message>
    <message>
        <location filename="../widgets/calibration_wizard.cpp" line="263" />
        <source>Abort (the robot holds)</source>
        <translation>Přerušit (robot zastaví)</translation>
    </message>
    <message>
        <location filename="../widgets/calibration_wizard.cpp" line="265" />
        <source>Pose</source>
        <translation>Poloha</translation>
    </message>
    <message>
        <location filename="../widgets/calibration_wizard.cpp" line="265" />
        <source>Brush</source>
        <translation>Kartáč</translation>
    </message>
    <message>
        <location filename="../widgets/calibration_wizard.cpp" line="265" />
        <source>State</source>
        <translation>Stav</translation>
    </message>
    <message>
        <location filename="../widgets/calibration_wizard.cpp" line="265" />
        <source>Attempts</source>
        <translation>Pokusy</translation>
    </message>
    <message>
        <location filename="../widgets/calibration_wizard.cpp" line="265" />
        <source>Residual force [N]</source>
        <translation>Zbytková síla [N]</translation>
    </message>
    <message>
        <location filename="../widgets/calibration_wizard.cpp" line="265" />
        <source>Residual moment [N·m]</source>
        <translation>Zbytkový moment [N·m]</translation>
    </message>
    <message>
        <location filename="../widgets/calibration_wizard.cpp" line="266" />
        <source>Result</source>
        <translation>Výsledek</translation>
    </message>
    <message>
        <location filename="../widgets/calibration_wizard.cpp" line="267" />
        <source>The calibrated tool beside the tool the controller uses now</source>
        <translation>Kalibrovaný nástroj vedle nástroje, který řízení používá nyní</translation>
    </message>
    <message>
        <location filename="../widgets/calibration_wizard.cpp" line="269" />
        <source>Current: %1</source>
        <translation>Současný: %1</translation>
    </message>
    <message>
        <location filename="../widgets/calibration_wizard.cpp" line="269" />
        <source>Calibrated</source>
        <translation>Kalibrovaný</translation>
    </message>
    <message>
        <location filename="../widgets/calibration_wizard.cpp" line="270" />
        <source>Save tool file…</source>
        <translation>Uložit soubor nástroje…</translation>
    </message>
    <message>
        <location filename="../widgets/calibration_wizard.cpp" line="271" />
        <source>Apply to the controller</source>
        <translation>Použít v řízení</translation>
    </message>
    <message>
        <location filename="../widgets/calibration_wizard.cpp" line="281" />
        <source>&lt;p&gt;The arm moves the tool to &lt;b&gt;%1 orientations&lt;/b&gt; around one point above the shoe stand, waits until it is still and records the wrench at each pose for a second. From these the console finds the tool's mass, centre of mass and the wrench offset, and, with the brush motor running, the motor's switch-on shift. This takes about &lt;b&gt;%2 min&lt;/b&gt;.&lt;/p&gt;&lt;p&gt;&lt;b&gt;The arm moves.&lt;/b&gt; Before every move the target pose is shown in blue in the 3D view and you are asked to confirm. Mount the tool and keep it &lt;b&gt;free&lt;/b&gt;: nothing may touch the tool, the brush or the cable during the recordings (a disturbed recording is repeated).&lt;/p&gt;&lt;p&gt;Abort or Cancel at any step: the robot holds where it is under a latched stop (Acknowledge to continue).&lt;/p&gt;</source>
        <translation>&lt;p&gt;Rameno natočí nástroj do &lt;b&gt;%1 orientací&lt;/b&gt; kolem jednoho bodu nad stojanem boty, počká, až se ustálí, a v každé poloze sekundu zaznamenává silový vektor. Z toho konzole určí hmotnost nástroje, jeho těžiště a offset silového vektoru a při běžícím motoru kartáče i posun po jeho zapnutí. Trvá to asi &lt;b&gt;%2 min&lt;/b&gt;.&lt;/p&gt;&lt;p&gt;&lt;b&gt;Rameno se pohybuje.&lt;/b&gt; Před každým pohybem se cílová poloha zobrazí modře ve 3D pohledu a budete požádáni o potvrzení. Namontujte nástroj a nechte jej &lt;b&gt;volný&lt;/b&gt;: během záznamu se nástroje, kartáče ani kabelu nesmí nic dotýkat (narušený záznam se opakuje).&lt;/p&gt;&lt;p&gt;Přerušit nebo zrušit lze v kterémkoli kroku: robot zůstane stát na místě se zablokovaným zastavením (pokračujte potvrzením).&lt;/p&gt;</translation>
    </message>
    <message>
        <location filename="../widgets/calibration_wizard.cpp" line="332" />
        <source>A stop is latched: acknowledge it first</source>
        <translation>Zastavení je zablokováno: nejprve je potvrďte</translation>
    </message>
    <message>
        <location filename="../widgets/calibration_wizard.cpp" line="333" />
        <source>An experiment is running</source>
        <translation>Probíhá experiment</translation>
    </message>
    <message>
        <location filename="../widgets/calibration_wizard.cpp" line="338" />
        <location filename="../widgets/calibration_wizard.cpp" line="346" />
        <source>Baseline: %1</source>
        <translation>Referenční měření: %1</translation>
    </message>
    <message>
        <location filename="../widgets/calibration_wizard.cpp" line="343" />
        <source>No calibration poses from here: %1</source>
        <translation>Odsud nejsou kalibrační polohy: %1</translation>
    </message>
    <message>
        <location filename="../widgets/calibration_wizard.cpp" line="353" />
        <source>Baseline: %1 poses, apparent mass %2 kg (the arm's model error), subtracted</source>
        <translation>Referenční měření: %1 poloh, zdánlivá hmotnost %2 kg (chyba modelu ramene), odečte se</translation>
    </message>
    <message>
        <location filename="../widgets/calibration_wizard.cpp" line="357" />
        <source>No baseline: the arm's model error (about 1 % of the mass) stays in the result</source>
        <translation>Bez referenčního měření: chyba modelu ramene (asi 1 % hmotnosti) zůstane ve výsledku</translation>
    </message>
    <message>
        <location filename="../widgets/calibration_wizard.cpp" line="377" />
        <location filename="../widgets/calibration_wizard.cpp" line="420" />
        <location filename="../widgets/calibration_wizard.cpp" line="426" />
        <location filename="../widgets/calibration_wizard.cpp" line="459" />
        <location filename="../widgets/calibration_wizard.cpp" line="477" />
        <source>on</source>
        <translation>zap.</translation>
    </message>
    <message>
        <location filename="../widgets/calibration_wizard.cpp" line="377" />
        <location filename="../widgets/calibration_wizard.cpp" line="420" />
        <location filename="../widgets/calibration_wizard.cpp" line="426" />
        <location filename="../widgets/calibration_wizard.cpp" line="459" />
        <location filename="../widgets/calibration_wizard.cpp" line="477" />
        <source>off</source>
        <translation>vyp.</translation>
    </message>
    <message>
        <location filename="../widgets/calibration_wizard.cpp" line="382" />
        <source>Estimate: from the sixth recorded pose</source>
        <translation>Odhad: od šesté zaznamenané polohy</translation>
    </message>
    <message>
        <location filename="../widgets/calibration_wizard.cpp" line="395" />
        <source>Not started: %1</source>
        <translation>Nespuštěno: %1</translation>
    </message>
    <message>
        <location filename="../widgets/calibration_wizard.cpp" line="399" />
        <source>Waiting for the first confirmation</source>
        <translation>Čeká se na první potvrzení</translation>
    </message>
    <message>
        <location filename="../widgets/calibration_wizard.cpp" line="416" />
        <source>awaiting confirmation</source>
        <translation>čeká na potvrzení</translation>
    </message>
    <message>
        <location filename="../widgets/calibration_wizard.cpp" line="417" />
        <source>Pose %1 of %2 (brush %3): confirm the move (the target is shown in blue in the 3D view)</source>
        <translation>Poloha %1 z %2 (kartáč %3): potvrďte pohyb (cíl je modře ve 3D pohledu)</translation>
    </message>
    <message>
        <location filename="../widgets/calibration_wizard.cpp" line="422" />
        <source>Move the arm to calibration pose %1 of %2 (brush %3)? The target is shown in blue in the 3D view; the arm moves with compliance off. Keep clear of it.</source>
        <translation>Přesunout rameno do kalibrační polohy %1 z %2 (kartáč %3)? Cíl je modře ve 3D pohledu; rameno se pohybuje s vypnutou poddajností. Nezdržujte se v jeho dosahu.</translation>
    </message>
    <message>
        <location filename="../widgets/calibration_wizard.cpp" line="427" />
        <source>Calibration: move the arm?</source>
        <translation>Kalibrace: pohnout ramenem?</translation>
    </message>
    <message>
        <location filename="../widgets/calibration_wizard.cpp" line="430" />
        <source>not confirmed</source>
        <translation>nepotvrzeno</translation>
    </message>
    <message>
        <location filename="../widgets/calibration_wizard.cpp" line="437" />
        <source>moving</source>
        <translation>pohyb</translation>
    </message>
    <message>
        <location filename="../widgets/calibration_wizard.cpp" line="438" />
        <source>settling</source>
        <translation>ustalování</translation>
    </message>
    <message>
        <location filename="../widgets/calibration_wizard.cpp" line="439" />
        <source>recording</source>
        <translation>záznam</translation>
    </message>
    <message>
        <location filename="../widgets/calibration_wizard.cpp" line="440" />
        <source>disturbed: repeating</source>
        <translation>narušeno: opakuje se</translation>
    </message>
    <message>
        <location filename="../widgets/calibration_wizard.cpp" line="441" />
        <source>brush spinning up</source>
        <translation>kartáč se roztáčí</translation>
    </message>
    <message>
        <location filename="../widgets/calibration_wizard.cpp" line="456" />
        <source>Pose %1 of %2 (brush %3): %4</source>
        <translation>Poloha %1 z %2 (kartáč %3): %4</translation>
    </message>
    <message>
        <location filename="../widgets/calibration_wizard.cpp" line="464" />
        <source>recorded</source>
        <translation>zaznamenáno</translation>
    </message>
    <message>
        <location filename="../widgets/calibration_wizard.cpp" line="475" />
        <source>Estimate (brush %1, %2 poses): mass %3 kg, centre of mass %4 mm, offset f %5 N, m %6 N·m; condition number %7</source>
        <translation>Odhad (kartáč %1, %2 poloh): hmotnost %3 kg, těžiště %4 mm, offset f %5 N, m %6 N·m; číslo podmíněnosti %7</translation>
    </message>
    <message>
        <location filename="../widgets/calibration_wizard.cpp" line="485" />
        <source>Estimate: from the sixth recorded pose (%1 recorded)</source>
        <translation>Odhad: od šesté zaznamenané polohy (zaznamenáno %1)</translation>
    </message>
    <message>
        <location filename="../widgets/calibration_wizard.cpp" line="506" />
        <source>Completed: %1 recordings, %2 repeated after a disturbance. Next: the result.</source>
        <translation>Dokončeno: %1 záznamů, %2 opakováno po narušení. Dále: výsledek.</translation>
    </message>
    <message>
        <location filename="../widgets/calibration_wizard.cpp" line="521" />
        <source>Not completed: %1. The robot holds where it is; acknowledge the stop to continue.</source>
        <translation>Nedokončeno: %1. Robot stojí na místě; pro pokračování potvrďte zastavení.</translation>
    </message>
    <message>
        <location filename="../widgets/calibration_wizard.cpp" line="535" />
        <source>%1 poses, condition number %2 (refused above %3), largest residual %4 N, %5 recordings repeated; baseline %6.</source>
        <translation>%1 poloh, číslo podmíněnosti %2 (odmítá se nad %3), největší zbytek %4 N, opakováno %5 záznamů; referenční měření %6.</translation>
    </message>
    <message>
        <location filename="../widgets/calibration_wizard.cpp" line="542" />
        <source>subtracted</source>
        <translation>odečteno</translation>
    </message>
    <message>
        <location filename="../widgets/calibration_wizard.cpp" line="542" />
        <source>none (the arm's model error is in the result)</source>
        <translation>žádné (chyba modelu ramene je ve výsledku)</translation>
    </message>
    <message>
        <location filename="../widgets/calibration_wizard.cpp" line="552" />
        <source>total mass [kg]</source>
        <translation>celková hmotnost [kg]</translation>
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
        <translation>těžiště [mm]</translation>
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
        <translation>%1: hmotnost [kg]</translation>
    </message>
    <message>
        <location filename="../widgets/calibration_wizard.cpp" line="565" />
        <source>%1: centre of mass [mm]</source>
        <translation>%1: těžiště [mm]</translation>
    </message>
    <message>
        <location filename="../widgets/calibration_wizard.cpp" line="569" />
        <source>wrench offset, force [N]</source>
        <translation>offset, síla [N]</translation>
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
        <translation>offset, moment [N·m]</translation>
    </message>
    <message>
        <location filename="../widgets/calibration_wizard.cpp" line="575" />
        <source>N·m</source>
        <translation>N·m</translation>
    </message>
    <message>
        <location filename="../widgets/calibration_wizard.cpp" line="576" />
        <source>brush-on offset, force [N]</source>
        <translation>offset při zapnutém kartáči, síla [N]</translation>
    </message>
    <message>
        <location filename="../widgets/calibration_wizard.cpp" line="577" />
        <source>not measured (kept)</source>
        <translation>neměřeno (ponecháno)</translation>
    </message>
    <message>
        <location filename="../widgets/calibration_wizard.cpp" line="593" />
        <source>Changed by %1 (it matters from %2 %3): check the tool before applying it</source>
        <translation>Změna o %1 (podstatná od %2 %3): před použitím nástroj zkontrolujte</translation>
    </message>
    <message>
        <location filename="../widgets/calibration_wizard.cpp" line="595" />
        <source>%1 by %2</source>
        <translation>%1 o %2</translation>
    </message>
    <message>
        <location filename="../widgets/calibration_wizard.cpp" line="602" />
        <source>No difference that matters against the current tool file (mass within %1 kg, centre of mass within %2 mm, offsets within %3 N and %4 N·m).</source>
        <translation>Proti současnému souboru nástroje žádný podstatný rozdíl (hmotnost do %1 kg, těžiště do %2 mm, offsety do %3 N a %4 N·m).</translation>
    </message>
    <message>
        <location filename="../widgets/calibration_wizard.cpp" line="606" />
        <source>Differences that matter (highlighted): %1. Check the tool's mounting before applying it.</source>
        <translation>Podstatné rozdíly (zvýrazněné): %1. Před použitím zkontrolujte upevnění nástroje.</translation>
    </message>
    <message>
        <location filename="../widgets/calibration_wizard.cpp" line="635" />
        <location filename="../widgets/calibration_wizard.cpp" line="674" />
        <source>no calibrated tool</source>
        <translation>žádný kalibrovaný nástroj</translation>
    </message>
    <message>
        <location filename="../widgets/calibration_wizard.cpp" line="642" />
        <source>%1: cannot be written</source>
        <translation>%1: nelze zapsat</translation>
    </message>
    <message>
        <location filename="../widgets/calibration_wizard.cpp" line="653" />
        <source>%1 saved, but the report %2 cannot be written</source>
        <translation>%1 uložen, ale zprávu %2 nelze zapsat</translation>
    </message>
    <message>
        <location filename="../widgets/calibration_wizard.cpp" line="657" />
        <source>Saved the tool file to %1 and the report to %2</source>
        <translation>Soubor nástroje uložen do %1 a zpráva do %2</translation>
    </message>
    <message>
        <location filename="../widgets/calibration_wizard.cpp" line="665" />
        <source>Save the tool file</source>
        <translation>Uložit soubor nástroje</translation>
    </message>
    <message>
        <location filename="../widgets/calibration_wizard.cpp" line="666" />
        <source>Tool files (*.yaml)</source>
        <translation>Soubory nástrojů (*.yaml)</translation>
    </message>
    <message>
        <location filename="../widgets/calibration_wizard.cpp" line="678" />
        <source>Applied: the controller compensates the calibrated tool (%1 kg) from its next cycle</source>
        <translation>Použito: řízení kompenzuje kalibrovaný nástroj (%1 kg) od příštího cyklu</translation>
    </message>
    <message>
        <location filename="../widgets/calibration_wizard.cpp" line="686" />
        <source>Apply the calibrated tool?</source>
        <translation>Použít kalibrovaný nástroj?</translation>
    </message>
    <message>
        <location filename="../widgets/calibration_wizard.cpp" line="687" />
        <source>Apply the calibrated tool (%1 kg) to the controller? The compensated force changes at once; with compliance on the arm may move by the difference.</source>
        <translation>Použít kalibrovaný nástroj (%1 kg) v řízení? Kompenzovaná síla se změní okamžitě; se zapnutou poddajností se rameno může o rozdíl pohnout.</translation>
    </message>
    <message>
        <location filename="../widgets/calibration_wizard.cpp" line="692" />
        <source>Not applied: %1</source>
        <translation>Nepoužito: %1</translation>
    </message>
</context>
<context>
    <name>capek::console::CheckDialog</name>
    <message>
        <location filename="../widgets/check_dialog.cpp" line="97" />
        <source>Folder for the check reports</source>
        <translation>Složka pro zprávy z kontrol</translation>
    </message>
    <message>
        <location filename="../widgets/check_dialog.cpp" line="124" />
        <source>Choose a folder for the report.</source>
        <translation>Vyberte složku pro zprávu.</translation>
    </message>
    <message>
        <location filename="../widgets/check_dialog.cpp" line="127" />
        <source>Not started: %1</source>
        <translation>Nespuštěno: %1</translation>
    </message>
    <message>
        <location filename="../widgets/check_dialog.cpp" line="136" />
        <source>Checking… the robot is answered with its own position; nothing moves.</source>
        <translation>Kontroluje se… robotu se odpovídá jeho vlastní polohou; nic se nepohne.</translation>
    </message>
    <message>
        <location filename="../widgets/check_dialog.cpp" line="156" />
        <source>Check connection</source>
        <translation>Kontrola spojení</translation>
    </message>
    <message>
        <location filename="../widgets/check_dialog.cpp" line="157" />
        <source>A monitor-only session before anything moves: the console answers the robot with its own position and never commands motion, then judges the period, the connection's quality and latency, the robot's state and modes, the joints' margins, the payload against the tool file, the e-stops and I/O, and the controller's clock.</source>
        <translation>Relace jen pro sledování, než se cokoli pohne: konzole odpovídá robotu jeho vlastní polohou a nikdy nepřikazuje pohyb; pak posoudí periodu, kvalitu a zpoždění spojení, stav a režimy robota, rezervy kloubů, zátěž proti souboru nástroje, nouzová zastavení a I/O a hodiny řídicí jednotky.</translation>
    </message>
    <message>
        <location filename="../widgets/check_dialog.cpp" line="161" />
        <source>Duration</source>
        <translation>Doba trvání</translation>
    </message>
    <message>
        <location filename="../widgets/check_dialog.cpp" line="162" />
        <source>Report folder</source>
        <translation>Složka pro zprávu</translation>
    </message>
    <message>
        <location filename="../widgets/check_dialog.cpp" line="163" />
        <source>Choose…</source>
        <translation>Vybrat…</translation>
    </message>
    <message>
        <location filename="../widgets/check_dialog.cpp" line="164" />
        <source>Start check</source>
        <translation>Spustit kontrolu</translation>
    </message>
    <message>
        <location filename="../widgets/check_dialog.cpp" line="165" />
        <source>Close</source>
        <translation>Zavřít</translation>
    </message>
    <message>
        <location filename="../widgets/check_dialog.cpp" line="166" />
        <source>Finding</source>
        <translation>Zjištění</translation>
    </message>
    <message>
        <location filename="../widgets/check_dialog.cpp" line="166" />
        <source>Verdict</source>
        <translation>Výsledek</translation>
    </message>
    <message>
        <location filename="../widgets/check_dialog.cpp" line="166" />
        <source>Figure</source>
        <translation>Hodnota</translation>
    </message>
    <message>
        <location filename="../widgets/check_dialog.cpp" line="178" />
        <source>The check runs over FRI only: start the console with --robot HOST[:PORT].</source>
        <translation>Kontrola běží jen přes FRI: spusťte konzoli s --robot HOST[:PORT].</translation>
    </message>
    <message>
        <location filename="../widgets/check_dialog.cpp" line="180" />
        <source>Waiting for the robot's FRI session…</source>
        <translation>Čeká se na relaci FRI robota…</translation>
    </message>
    <message>
        <location filename="../widgets/check_dialog.cpp" line="184" />
        <source>Connection</source>
        <translation>Spojení</translation>
    </message>
    <message>
        <location filename="../widgets/check_dialog.cpp" line="185" />
        <source>Period and receive multiplier</source>
        <translation>Perioda a násobitel příjmu</translation>
    </message>
    <message>
        <location filename="../widgets/check_dialog.cpp" line="186" />
        <source>Connection quality</source>
        <translation>Kvalita spojení</translation>
    </message>
    <message>
        <location filename="../widgets/check_dialog.cpp" line="187" />
        <source>Reply latency and missed periods</source>
        <translation>Zpoždění odpovědí a vynechané periody</translation>
    </message>
    <message>
        <location filename="../widgets/check_dialog.cpp" line="188" />
        <source>Session and motion</source>
        <translation>Relace a pohyb</translation>
    </message>
    <message>
        <location filename="../widgets/check_dialog.cpp" line="189" />
        <source>Safety state</source>
        <translation>Stav bezpečnosti</translation>
    </message>
    <message>
        <location filename="../widgets/check_dialog.cpp" line="190" />
        <source>Operation mode</source>
        <translation>Provozní režim</translation>
    </message>
    <message>
        <location filename="../widgets/check_dialog.cpp" line="191" />
        <source>Drives</source>
        <translation>Pohony</translation>
    </message>
    <message>
        <location filename="../widgets/check_dialog.cpp" line="192" />
        <source>Control mode</source>
        <translation>Režim řízení</translation>
    </message>
    <message>
        <location filename="../widgets/check_dialog.cpp" line="193" />
        <source>Joints and limit margins</source>
        <translation>Klouby a rezervy k mezím</translation>
    </message>
    <message>
        <location filename="../widgets/check_dialog.cpp" line="194" />
        <source>Payload (τ_ext at rest against the tool file)</source>
        <translation>Zátěž (τ_ext v klidu proti souboru nástroje)</translation>
    </message>
    <message>
        <location filename="../widgets/check_dialog.cpp" line="195" />
        <source>E-stop circuits</source>
        <translation>Obvody nouzového zastavení</translation>
    </message>
    <message>
        <location filename="../widgets/check_dialog.cpp" line="196" />
        <source>I/O box signals</source>
        <translation>Signály I/O boxu</translation>
    </message>
    <message>
        <location filename="../widgets/check_dialog.cpp" line="197" />
        <source>Clock and timestamp regularity</source>
        <translation>Hodiny a pravidelnost časových značek</translation>
    </message>
    <message>
        <location filename="../widgets/check_dialog.cpp" line="207" />
        <source>ACTIVE</source>
        <translation>AKTIVNÍ</translation>
    </message>
    <message>
        <location filename="../widgets/check_dialog.cpp" line="207" />
        <source>released</source>
        <translation>uvolněno</translation>
    </message>
    <message>
        <location filename="../widgets/check_dialog.cpp" line="208" />
        <source>smartPAD %1, external A %2, external B %3, partner %4</source>
        <translation>smartPAD %1, externí A %2, externí B %3, partner %4</translation>
    </message>
    <message>
        <location filename="../widgets/check_dialog.cpp" line="215" />
        <source>%1 of %2 terminals set (%3); brush output %4</source>
        <translation>nastaveno %1 z %2 svorek (%3); výstup kartáče %4</translation>
    </message>
    <message>
        <location filename="../widgets/check_dialog.cpp" line="218" />
        <source>none</source>
        <translation>žádné</translation>
    </message>
    <message>
        <location filename="../widgets/check_dialog.cpp" line="219" />
        <source>ON</source>
        <translation>ZAP.</translation>
    </message>
    <message>
        <location filename="../widgets/check_dialog.cpp" line="219" />
        <source>off</source>
        <translation>vyp.</translation>
    </message>
    <message>
        <location filename="../widgets/check_dialog.cpp" line="221" />
        <source>no monitoring message</source>
        <translation>žádná zpráva sledování</translation>
    </message>
    <message>
        <location filename="../widgets/check_dialog.cpp" line="222" />
        <source>sendPeriod not reported</source>
        <translation>sendPeriod nehlášena</translation>
    </message>
    <message>
        <location filename="../widgets/check_dialog.cpp" line="223" />
        <source>τ_ext not reported</source>
        <translation>τ_ext nehlášen</translation>
    </message>
    <message>
        <location filename="../widgets/check_dialog.cpp" line="224" />
        <source>no timestamps</source>
        <translation>žádná časová razítka</translation>
    </message>
    <message>
        <location filename="../widgets/check_dialog.cpp" line="236" />
        <source>pass</source>
        <translation>vyhovuje</translation>
    </message>
    <message>
        <location filename="../widgets/check_dialog.cpp" line="237" />
        <source>warn</source>
        <translation>varování</translation>
    </message>
    <message>
        <location filename="../widgets/check_dialog.cpp" line="238" />
        <source>fail</source>
        <translation>nevyhovuje</translation>
    </message>
    <message>
        <location filename="../widgets/check_dialog.cpp" line="256" />
        <source>PASS</source>
        <translation>VYHOVUJE</translation>
    </message>
    <message>
        <location filename="../widgets/check_dialog.cpp" line="257" />
        <source>WARN</source>
        <translation>VAROVÁNÍ</translation>
    </message>
    <message>
        <location filename="../widgets/check_dialog.cpp" line="258" />
        <source>FAIL</source>
        <translation>NEVYHOVUJE</translation>
    </message>
    <message>
        <location filename="../widgets/check_dialog.cpp" line="259" />
        <source>Result: %1. Report: %2</source>
        <translation>Výsledek: %1. Zpráva: %2</translation>
    </message>
    <message>
        <location filename="../widgets/check_dialog.cpp" line="260" />
        <source>Result: %1. The report could not be written: %2</source>
        <translation>Výsledek: %1. Zprávu nelze zapsat: %2</translation>
    </message>
</context>
<context>
    <name>capek::console::CleanPanel</name>
    <message>
        <location filename="../widgets/clean_panel.cpp" line="73" />
        <source>N, last %1 s</source>
        <translation>N, posledních %1 s</translation>
    </message>
    <message>
        <location filename="../widgets/clean_panel.cpp" line="277" />
        <source>Open a shoe file</source>
        <translation>Otevřít soubor boty</translation>
    </message>
    <message>
        <location filename="../widgets/clean_panel.cpp" line="278" />
        <source>Shoe files (*.yaml *.yml);;All files (*)</source>
        <translation>Soubory bot (*.yaml *.yml);;Všechny soubory (*)</translation>
    </message>
    <message>
        <location filename="../widgets/clean_panel.cpp" line="322" />
        <source>Cannot use %1:
%2</source>
        <translation>%1 nelze použít:
%2</translation>
    </message>
    <message>
        <location filename="../widgets/clean_panel.cpp" line="408" />
        <source>%1 strokes, %2 (estimated), on %3</source>
        <translation>Počet tahů %1, %2 (odhad), bota %3</translation>
    </message>
    <message>
        <location filename="../widgets/clean_panel.cpp" line="412" />
        <source>Planned where the touches found the shoe.</source>
        <translation>Naplánováno tam, kde dotyky botu našly.</translation>
    </message>
    <message>
        <location filename="../widgets/clean_panel.cpp" line="414" />
        <source>First %1 touches find where the shoe really is; the strokes are then planned there.</source>
        <translation>Nejprve %1 dotyků zjistí, kde bota skutečně je; tahy se pak naplánují tam.</translation>
    </message>
    <message>
        <location filename="../widgets/clean_panel.cpp" line="417" />
        <source>The shoe is set down where it is shown in blue when the run starts.</source>
        <translation>Po spuštění se bota postaví tam, kde je zobrazena modře.</translation>
    </message>
    <message>
        <location filename="../widgets/clean_panel.cpp" line="422" />
        <source>%1. %2 (%3, %4 s)</source>
        <translation>%1. %2 (%3, %4 s)</translation>
    </message>
    <message>
        <location filename="../widgets/clean_panel.cpp" line="447" />
        <source>Running…</source>
        <translation>Běží…</translation>
    </message>
    <message>
        <location filename="../widgets/clean_panel.cpp" line="471" />
        <source>Resume the cleaning?</source>
        <translation>Pokračovat v čištění?</translation>
    </message>
    <message>
        <location filename="../widgets/clean_panel.cpp" line="471" />
        <source>Clean the shoe?</source>
        <translation>Vyčistit botu?</translation>
    </message>
    <message>
        <location filename="../widgets/clean_panel.cpp" line="474" />
        <source>First target: %1</source>
        <translation>První cíl: %1</translation>
    </message>
    <message>
        <location filename="../widgets/clean_panel.cpp" line="490" />
        <source>Refused: %1</source>
        <translation>Odmítnuto: %1</translation>
    </message>
    <message>
        <location filename="../widgets/clean_panel.cpp" line="496" />
        <source>Completed: %1 of %2 strokes brushed.</source>
        <translation>Dokončeno: vykartáčováno %1 z %2 tahů.</translation>
    </message>
    <message>
        <location filename="../widgets/clean_panel.cpp" line="498" />
        <source>Aborted in stroke %1 of %2: %3</source>
        <translation>Přerušeno v tahu %1 z %2: %3</translation>
    </message>
    <message>
        <location filename="../widgets/clean_panel.cpp" line="500" />
        <source>Not completed (stroke %1 of %2): %3</source>
        <translation>Nedokončeno (tah %1 z %2): %3</translation>
    </message>
    <message>
        <location filename="../widgets/clean_panel.cpp" line="501" />
        <source>Resumed after a stop: %1×</source>
        <translation>Pokračování po zastavení: %1×</translation>
    </message>
    <message>
        <location filename="../widgets/clean_panel.cpp" line="503" />
        <source>Shoe found %1, %2, %3 mm and %4° from where expected (fit %5 mm RMS); the strokes planned there.</source>
        <translation>Bota nalezena %1, %2, %3 mm a %4° od očekávané polohy (shoda %5 mm RMS); tahy naplánovány tam.</translation>
    </message>
    <message>
        <location filename="../widgets/clean_panel.cpp" line="506" />
        <source>Normal-force RMS error: %1 N (target ≤ 1 N)</source>
        <translation>RMS chyba normálové síly: %1 N (cíl ≤ 1 N)</translation>
    </message>
    <message>
        <location filename="../widgets/clean_panel.cpp" line="507" />
        <source>Largest contact force: %1 N</source>
        <translation>Největší kontaktní síla: %1 N</translation>
    </message>
    <message>
        <location filename="../widgets/clean_panel.cpp" line="508" />
        <source>Upper brushed: %1 % (target ≥ 95 %)</source>
        <translation>Vykartáčovaný svršek: %1 % (cíl ≥ 95 %)</translation>
    </message>
    <message>
        <location filename="../widgets/clean_panel.cpp" line="509" />
        <source>Duration: %1 s (estimated %2 s)</source>
        <translation>Doba: %1 s (odhad %2 s)</translation>
    </message>
    <message>
        <location filename="../widgets/clean_panel.cpp" line="510" />
        <source>Forces from the physics (the simulated contact force).</source>
        <translation>Síly z fyziky (simulovaná kontaktní síla).</translation>
    </message>
    <message>
        <location filename="../widgets/clean_panel.cpp" line="511" />
        <source>Forces from the controller's estimate (its wrench along the planned normal).</source>
        <translation>Síly z odhadu regulátoru (jeho síla podél plánované normály).</translation>
    </message>
    <message>
        <location filename="../widgets/clean_panel.cpp" line="512" />
        <source>Files in %1: %2</source>
        <translation>Soubory v %1: %2</translation>
    </message>
    <message>
        <location filename="../widgets/clean_panel.cpp" line="513" />
        <source>Figures: %1</source>
        <translation>Obrázky: %1</translation>
    </message>
    <message>
        <location filename="../widgets/clean_panel.cpp" line="548" />
        <location filename="../widgets/clean_panel.cpp" line="549" />
        <source>Shoe</source>
        <translation>Bota</translation>
    </message>
    <message>
        <location filename="../widgets/clean_panel.cpp" line="552" />
        <source>built-in (%1)</source>
        <translation>vestavěná (%1)</translation>
    </message>
    <message>
        <location filename="../widgets/clean_panel.cpp" line="553" />
        <source>%1 (%2)</source>
        <translation>%1 (%2)</translation>
    </message>
    <message>
        <location filename="../widgets/clean_panel.cpp" line="555" />
        <source>Built-in</source>
        <translation>Vestavěná</translation>
    </message>
    <message>
        <location filename="../widgets/clean_panel.cpp" line="556" />
        <source>Open…</source>
        <translation>Otevřít…</translation>
    </message>
    <message>
        <location filename="../widgets/clean_panel.cpp" line="557" />
        <source>Brushing</source>
        <translation>Kartáčování</translation>
    </message>
    <message>
        <location filename="../widgets/clean_panel.cpp" line="558" />
        <source>Force [N]</source>
        <translation>Síla [N]</translation>
    </message>
    <message>
        <location filename="../widgets/clean_panel.cpp" line="559" />
        <source>Limit [N]</source>
        <translation>Mez [N]</translation>
    </message>
    <message>
        <location filename="../widgets/clean_panel.cpp" line="560" />
        <source>Speed [mm/s]</source>
        <translation>Rychlost [mm/s]</translation>
    </message>
    <message>
        <location filename="../widgets/clean_panel.cpp" line="561" />
        <source>Spacing [mm]</source>
        <translation>Rozteč [mm]</translation>
    </message>
    <message>
        <location filename="../widgets/clean_panel.cpp" line="562" />
        <source>The normal force the brush presses with, 1–30 N</source>
        <translation>Normálová síla, kterou kartáč tlačí, 1–30 N</translation>
    </message>
    <message>
        <location filename="../widgets/clean_panel.cpp" line="563" />
        <source>Above this force the arm stops (latched)</source>
        <translation>Nad touto silou se rameno zastaví (s blokováním)</translation>
    </message>
    <message>
        <location filename="../widgets/clean_panel.cpp" line="564" />
        <source>The roller's speed along a stroke</source>
        <translation>Rychlost válce podél tahu</translation>
    </message>
    <message>
        <location filename="../widgets/clean_panel.cpp" line="565" />
        <source>The distance between neighbouring strokes</source>
        <translation>Vzdálenost sousedních tahů</translation>
    </message>
    <message>
        <location filename="../widgets/clean_panel.cpp" line="566" />
        <source>Shoe shift (simulated cell)</source>
        <translation>Posun boty (simulovaná buňka)</translation>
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
        <translation>natočení [°]</translation>
    </message>
    <message>
        <location filename="../widgets/clean_panel.cpp" line="574" />
        <source>Only with the embedded simulated cell: on the robot the shoe is where it stands.</source>
        <translation>Jen u vestavěné simulované buňky: u robotu stojí bota tam, kde stojí.</translation>
    </message>
    <message>
        <location filename="../widgets/clean_panel.cpp" line="575" />
        <source>Clean the shoe</source>
        <translation>Vyčistit botu</translation>
    </message>
    <message>
        <location filename="../widgets/clean_panel.cpp" line="576" />
        <source>Output folder</source>
        <translation>Výstupní složka</translation>
    </message>
    <message>
        <location filename="../widgets/clean_panel.cpp" line="577" />
        <source>Preview</source>
        <translation>Náhled</translation>
    </message>
    <message>
        <location filename="../widgets/clean_panel.cpp" line="578" />
        <source>Plan the strokes and show them in the 3D view; nothing moves</source>
        <translation>Naplánuje tahy a ukáže je ve 3D pohledu; nic se nepohne</translation>
    </message>
    <message>
        <location filename="../widgets/clean_panel.cpp" line="579" />
        <source>The built-in test shoe</source>
        <translation>Vestavěná zkušební bota</translation>
    </message>
    <message>
        <location filename="../widgets/clean_panel.cpp" line="580" />
        <source>A shoe description (YAML) or a scanned mesh</source>
        <translation>Popis boty (YAML) nebo naskenovaná síť</translation>
    </message>
    <message>
        <location filename="../widgets/clean_panel.cpp" line="581" />
        <source>Each cleaning writes a new subfolder here</source>
        <translation>Každé čištění sem zapíše novou podsložku</translation>
    </message>
    <message>
        <location filename="../widgets/clean_panel.cpp" line="582" />
        <source>Ends the cleaning; the arm holds where it is</source>
        <translation>Ukončí čištění; rameno zůstane stát, kde je</translation>
    </message>
    <message>
        <location filename="../widgets/clean_panel.cpp" line="584" />
        <source>Moves the simulated shoe away from where the plan expects it</source>
        <translation>Posune simulovanou botu z místa, kde ji plán čeká</translation>
    </message>
    <message>
        <location filename="../widgets/clean_panel.cpp" line="585" />
        <source>Run…</source>
        <translation>Spustit…</translation>
    </message>
    <message>
        <location filename="../widgets/clean_panel.cpp" line="586" />
        <source>Abort</source>
        <translation>Přerušit</translation>
    </message>
    <message>
        <location filename="../widgets/clean_panel.cpp" line="587" />
        <source>Overall</source>
        <translation>Celkem</translation>
    </message>
    <message>
        <location filename="../widgets/clean_panel.cpp" line="589" />
        <source>The plan cannot be made: %1</source>
        <translation>Plán nelze sestavit: %1</translation>
    </message>
    <message>
        <location filename="../widgets/clean_panel.cpp" line="593" />
        <source>Preview plans the strokes (nothing moves).</source>
        <translation>Náhled naplánuje tahy (nic se nepohne).</translation>
    </message>
    <message>
        <location filename="../widgets/clean_panel.cpp" line="608" />
        <source>Acknowledge the stop first</source>
        <translation>Nejprve potvrďte zastavení</translation>
    </message>
    <message>
        <location filename="../widgets/clean_panel.cpp" line="608" />
        <source>Brushes the shoe (asks first)</source>
        <translation>Vykartáčuje botu (nejdřív se zeptá)</translation>
    </message>
    <message>
        <location filename="../widgets/clean_panel.cpp" line="622" />
        <source>Finding the shoe: touch %1 of %2 (the brush still)</source>
        <translation>Hledání boty: dotyk %1 z %2 (kartáč stojí)</translation>
    </message>
    <message>
        <location filename="../widgets/clean_panel.cpp" line="626" />
        <source>Waiting for confirmation</source>
        <translation>Čeká na potvrzení</translation>
    </message>
    <message>
        <location filename="../widgets/clean_panel.cpp" line="631" />
        <source>Stroke %1 of %2: %3</source>
        <translation>Tah %1 z %2: %3</translation>
    </message>
    <message>
        <location filename="../widgets/clean_panel.cpp" line="623" />
        <location filename="../widgets/clean_panel.cpp" line="632" />
        <source>Stopped: acknowledge to be asked whether to resume from it</source>
        <translation>Zastaveno: po potvrzení zastavení přijde dotaz, zda od něj pokračovat</translation>
    </message>
    <message>
        <location filename="../widgets/clean_panel.cpp" line="572" />
        <source>Where the shoe really stands against where the plan expects it: the plan does not know the shift; the touches find the shoe and the force its surface.</source>
        <translation>Kde bota skutečně stojí oproti tomu, kde ji čeká plán: plán posun nezná; botu najdou dotyky a její povrch síla.</translation>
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
        <translation>Normálová síla: %1 N (požadovaná %2 N; %3)</translation>
    </message>
    <message>
        <location filename="../widgets/clean_panel.cpp" line="643" />
        <source>the simulated contact force</source>
        <translation>simulovaná kontaktní síla</translation>
    </message>
    <message>
        <location filename="../widgets/clean_panel.cpp" line="643" />
        <source>the controller's estimate</source>
        <translation>odhad regulátoru</translation>
    </message>
    <message>
        <location filename="../widgets/clean_panel.cpp" line="652" />
        <source>Coverage: %1 % of the upper (%2 of %3 cells brushed; green in the 3D view)</source>
        <translation>Pokrytí: %1 % svršku (vykartáčováno %2 z %3 buněk; zeleně ve 3D pohledu)</translation>
    </message>
</context>
<context>
    <name>capek::console::Confirmation</name>
    <message>
        <location filename="../widgets/confirmation.cpp" line="52" />
        <source>&amp;Yes</source>
        <translation>&amp;Ano</translation>
    </message>
    <message>
        <location filename="../widgets/confirmation.cpp" line="53" />
        <source>&amp;No</source>
        <translation>&amp;Ne</translation>
    </message>
</context>
<context>
    <name>capek::console::ControllerFacade</name>
    <message>
        <location filename="../widgets/controller_facade.cpp" line="68" />
        <source>unknown pose '%1'</source>
        <translation>neznámá poloha '%1'</translation>
    </message>
    <message>
        <location filename="../widgets/controller_facade.cpp" line="73" />
        <source>no built-in tool for the cell's mount</source>
        <translation>pro nástroj buňky není vestavěný popis</translation>
    </message>
    <message>
        <location filename="../widgets/controller_facade.cpp" line="162" />
        <source>period_s: must be the link's period, %1 s</source>
        <translation>period_s: musí být perioda spojení, %1 s</translation>
    </message>
    <message>
        <location filename="../widgets/controller_facade.cpp" line="167" />
        <source>an experiment, a calibration or a cleaning is running: apply the settings after it</source>
        <translation>probíhá experiment, kalibrace nebo čištění: nastavení použijte až po něm</translation>
    </message>
    <message>
        <location filename="../widgets/controller_facade.cpp" line="233" />
        <source>no session with the robot: waiting for it</source>
        <translation>žádná relace s robotem: čeká se na ni</translation>
    </message>
    <message>
        <location filename="../widgets/controller_facade.cpp" line="234" />
        <source>the robot's session is refused: %1</source>
        <translation>relace robotu je odmítnuta: %1</translation>
    </message>
    <message>
        <location filename="../widgets/controller_facade.cpp" line="250" />
        <location filename="../widgets/controller_facade.cpp" line="259" />
        <location filename="../widgets/controller_facade_cleaning.cpp" line="67" />
        <source>the robot is stopped: acknowledge the stop first</source>
        <translation>robot stojí: nejprve potvrďte zastavení</translation>
    </message>
    <message>
        <location filename="../widgets/controller_facade.cpp" line="263" />
        <source>an experiment is running</source>
        <translation>běží experiment</translation>
    </message>
    <message>
        <location filename="../widgets/controller_facade.cpp" line="267" />
        <source>a calibration is running</source>
        <translation>probíhá kalibrace</translation>
    </message>
    <message>
        <location filename="../widgets/controller_facade.cpp" line="271" />
        <source>a cleaning is running</source>
        <translation>probíhá čištění</translation>
    </message>
    <message>
        <location filename="../widgets/controller_facade.cpp" line="275" />
        <source>the connection check is running</source>
        <translation>probíhá kontrola spojení</translation>
    </message>
    <message>
        <location filename="../widgets/controller_facade.cpp" line="279" />
        <source>the target is outside the joint limits</source>
        <translation>cíl je mimo limity kloubů</translation>
    </message>
    <message>
        <location filename="../widgets/controller_facade.cpp" line="510" />
        <source>the connection check runs over FRI only (start the console with --robot)</source>
        <translation>kontrola spojení běží jen přes FRI (spusťte konzoli s --robot)</translation>
    </message>
    <message>
        <location filename="../widgets/controller_facade.cpp" line="511" />
        <source>an experiment, a calibration, a cleaning or a check is running</source>
        <translation>probíhá experiment, kalibrace, čištění nebo kontrola</translation>
    </message>
    <message>
        <location filename="../widgets/controller_facade.cpp" line="514" />
        <source>the robot is moving: start the check once it holds</source>
        <translation>robot se pohybuje: kontrolu spusťte, až bude stát</translation>
    </message>
    <message>
        <location filename="../widgets/controller_facade.cpp" line="515" />
        <source>the duration must be 0.5–3600 s</source>
        <translation>doba trvání musí být 0,5–3600 s</translation>
    </message>
    <message>
        <location filename="../widgets/controller_facade.cpp" line="516" />
        <source>no folder for the report</source>
        <translation>chybí složka pro zprávu</translation>
    </message>
    <message>
        <location filename="../widgets/controller_facade.cpp" line="517" />
        <source>cannot make the folder %1</source>
        <translation>složku %1 nelze vytvořit</translation>
    </message>
    <message>
        <location filename="../widgets/controller_facade_activities.cpp" line="19" />
        <location filename="../widgets/controller_facade_activities.cpp" line="156" />
        <location filename="../widgets/controller_facade_cleaning.cpp" line="66" />
        <source>an experiment, a calibration or a cleaning is already running</source>
        <translation>již probíhá experiment, kalibrace nebo čištění</translation>
    </message>
    <message>
        <location filename="../widgets/controller_facade_activities.cpp" line="24" />
        <source>unknown experiment '%1'</source>
        <translation>neznámý experiment '%1'</translation>
    </message>
    <message>
        <location filename="../widgets/controller_facade_activities.cpp" line="128" />
        <source>an experiment, a calibration or a cleaning is running</source>
        <translation>probíhá experiment, kalibrace nebo čištění</translation>
    </message>
    <message>
        <location filename="../widgets/result_text.cpp" line="16" />
        <source>Refused: %1</source>
        <translation>Odmítnuto: %1</translation>
    </message>
    <message>
        <location filename="../widgets/result_text.cpp" line="18" />
        <source>Completed.</source>
        <translation>Dokončeno.</translation>
    </message>
    <message>
        <location filename="../widgets/result_text.cpp" line="19" />
        <source>Aborted: %1</source>
        <translation>Přerušeno: %1</translation>
    </message>
    <message>
        <location filename="../widgets/result_text.cpp" line="22" />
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
        <location filename="../widgets/experiment_form.cpp" line="125" />
        <source>unknown experiment</source>
        <translation>neznámý experiment</translation>
    </message>
</context>
<context>
    <name>capek::console::ExperimentsPanel</name>
    <message>
        <location filename="../widgets/experiments_panel.cpp" line="163" />
        <source>unknown pose %1</source>
        <translation>neznámá poloha %1</translation>
    </message>
    <message>
        <location filename="../widgets/experiments_panel.cpp" line="169" />
        <source>Move the robot</source>
        <translation>Pohyb robotu</translation>
    </message>
    <message>
        <location filename="../widgets/experiments_panel.cpp" line="167" />
        <source>Move the arm to %1 now?</source>
        <translation>Přesunout rameno nyní do %1?</translation>
    </message>
    <message>
        <location filename="../widgets/experiments_panel.cpp" line="203" />
        <source>Running…</source>
        <translation>Běží…</translation>
    </message>
    <message>
        <location filename="../widgets/experiments_panel.cpp" line="221" />
        <source>Motion</source>
        <translation>Pohyb</translation>
    </message>
    <message>
        <location filename="../widgets/experiments_panel.cpp" line="222" />
        <source>Pose</source>
        <translation>Poloha</translation>
    </message>
    <message>
        <location filename="../widgets/experiments_panel.cpp" line="223" />
        <source>Move…</source>
        <translation>Přesunout…</translation>
    </message>
    <message>
        <location filename="../widgets/experiments_panel.cpp" line="197" />
        <source>Run an experiment</source>
        <translation>Spustit experiment</translation>
    </message>
    <message>
        <location filename="../widgets/experiments_panel.cpp" line="196" />
        <source>The brush motor runs during the experiment.</source>
        <translation>Během experimentu běží motor kartáče.</translation>
    </message>
    <message>
        <location filename="../widgets/experiments_panel.cpp" line="197" />
        <source>Start?</source>
        <translation>Spustit?</translation>
    </message>
    <message>
        <location filename="../widgets/experiments_panel.cpp" line="224" />
        <source>Calibrate tool…</source>
        <translation>Kalibrovat nástroj…</translation>
    </message>
    <message>
        <location filename="../widgets/experiments_panel.cpp" line="225" />
        <source>Experiments (thesis chapter 9)</source>
        <translation>Experimenty (kapitola 9 práce)</translation>
    </message>
    <message>
        <location filename="../widgets/experiments_panel.cpp" line="226" />
        <source>Experiment</source>
        <translation>Experiment</translation>
    </message>
    <message>
        <location filename="../widgets/experiments_panel.cpp" line="234" />
        <source>Output folder</source>
        <translation>Výstupní složka</translation>
    </message>
    <message>
        <location filename="../widgets/experiments_panel.cpp" line="235" />
        <source>Run…</source>
        <translation>Spustit…</translation>
    </message>
    <message>
        <location filename="../widgets/experiments_panel.cpp" line="236" />
        <source>Abort</source>
        <translation>Přerušit</translation>
    </message>
    <message>
        <location filename="../widgets/experiments_panel.cpp" line="237" />
        <source>Open output folder</source>
        <translation>Otevřít výstupní složku</translation>
    </message>
    <message>
        <location filename="../widgets/experiments_panel.cpp" line="238" />
        <source>The named poses (resources/poses.yaml)</source>
        <translation>Pojmenované polohy (resources/poses.yaml)</translation>
    </message>
    <message>
        <location filename="../widgets/experiments_panel.cpp" line="239" />
        <source>Measure the tool's mass and centre of mass (the arm moves, after confirmation)</source>
        <translation>Změří hmotnost a těžiště nástroje (rameno se po potvrzení pohne)</translation>
    </message>
    <message>
        <location filename="../widgets/experiments_panel.cpp" line="240" />
        <source>The procedures of the thesis's chapter 9</source>
        <translation>Postupy z 9. kapitoly práce</translation>
    </message>
    <message>
        <location filename="../widgets/experiments_panel.cpp" line="241" />
        <source>Each run writes a new subfolder here</source>
        <translation>Každý běh sem zapíše novou podsložku</translation>
    </message>
    <message>
        <location filename="../widgets/experiments_panel.cpp" line="242" />
        <source>Shows the experiment's plan and asks before anything moves</source>
        <translation>Ukáže plán experimentu a zeptá se, než se cokoli pohne</translation>
    </message>
    <message>
        <location filename="../widgets/experiments_panel.cpp" line="243" />
        <source>Ends the experiment; the arm holds where it is</source>
        <translation>Ukončí experiment; rameno zůstane stát, kde je</translation>
    </message>
    <message>
        <location filename="../widgets/experiments_panel.cpp" line="244" />
        <source>The last run's folder</source>
        <translation>Složka posledního běhu</translation>
    </message>
    <message>
        <location filename="../widgets/experiments_panel.cpp" line="265" />
        <source>%1 %</source>
        <translation>%1 %</translation>
    </message>
    <message>
        <location filename="../widgets/experiments_panel.cpp" line="268" />
        <source>waiting for confirmation</source>
        <translation>čeká na potvrzení</translation>
    </message>
    <message>
        <location filename="../widgets/experiments_panel.cpp" line="268" />
        <source>Phase: %1</source>
        <translation>Fáze: %1</translation>
    </message>
    <message>
        <location filename="../widgets/experiments_panel.cpp" line="270" />
        <source>Fix the marked parameter first</source>
        <translation>Nejprve opravte označený parametr</translation>
    </message>
    <message>
        <location filename="../widgets/experiments_panel.cpp" line="271" />
        <location filename="../widgets/experiments_panel.cpp" line="274" />
        <source>Acknowledge the stop first</source>
        <translation>Nejprve potvrďte zastavení</translation>
    </message>
    <message>
        <location filename="../widgets/experiments_panel.cpp" line="274" />
        <source>Moves the arm to the pose (asks first)</source>
        <translation>Přesune rameno do polohy (nejdřív se zeptá)</translation>
    </message>
</context>
<context>
    <name>capek::console::HelpMenu</name>
    <message>
        <location filename="../widgets/help_menu.cpp" line="47" />
        <source>About Capek Console</source>
        <translation>O programu Capek Console</translation>
    </message>
    <message>
        <location filename="../widgets/help_menu.cpp" line="48" />
        <source>Keyboard shortcuts</source>
        <translation>Klávesové zkratky</translation>
    </message>
    <message>
        <location filename="../widgets/help_menu.cpp" line="49" />
        <source>Operator guide</source>
        <translation>Příručka operátora</translation>
    </message>
    <message>
        <location filename="../widgets/help_menu.cpp" line="50" />
        <source>3D view: mouse controls</source>
        <translation>3D pohled: ovládání myší</translation>
    </message>
    <message>
        <location filename="../widgets/help_menu.cpp" line="59" />
        <source>&lt;p&gt;The operator console of the KUKA LBR iiwa 7 shoe-cleaning cell.&lt;/p&gt;</source>
        <translation>&lt;p&gt;Operátorská konzole buňky pro čištění bot s robotem KUKA LBR iiwa 7.&lt;/p&gt;</translation>
    </message>
    <message>
        <location filename="../widgets/help_menu.cpp" line="60" />
        <source>Version</source>
        <translation>Verze</translation>
    </message>
    <message>
        <location filename="../widgets/help_menu.cpp" line="61" />
        <source>Build</source>
        <translation>Sestavení</translation>
    </message>
    <message>
        <location filename="../widgets/help_menu.cpp" line="61" />
        <source>%1, built %2 %3</source>
        <translation>%1, sestaveno %2 %3</translation>
    </message>
    <message>
        <location filename="../widgets/help_menu.cpp" line="63" />
        <source>Qt</source>
        <translation>Qt</translation>
    </message>
    <message>
        <location filename="../widgets/help_menu.cpp" line="63" />
        <source>%1 (built with %2)</source>
        <translation>%1 (sestaveno s %2)</translation>
    </message>
    <message>
        <location filename="../widgets/help_menu.cpp" line="64" />
        <source>Connection</source>
        <translation>Spojení</translation>
    </message>
    <message>
        <location filename="../widgets/help_menu.cpp" line="67" />
        <source>Esc</source>
        <translation>Esc</translation>
    </message>
    <message>
        <location filename="../widgets/help_menu.cpp" line="67" />
        <source>Software stop, from any window of the console (not the hardware emergency stop)</source>
        <translation>Softwarové zastavení z kteréhokoli okna konzole (není to hardwarové nouzové zastavení)</translation>
    </message>
    <message>
        <location filename="../widgets/help_menu.cpp" line="68" />
        <source>F1</source>
        <translation>F1</translation>
    </message>
    <message>
        <location filename="../widgets/help_menu.cpp" line="68" />
        <source>This operator guide</source>
        <translation>Tato příručka operátora</translation>
    </message>
    <message>
        <location filename="../widgets/help_menu.cpp" line="69" />
        <source>Alt+F, Alt+V, Alt+L, Alt+S, Alt+H</source>
        <translation>Alt+S, Alt+Z, Alt+J, Alt+N, Alt+V</translation>
    </message>
    <message>
        <location filename="../widgets/help_menu.cpp" line="69" />
        <source>The menus: File, View, Language, Settings, Help</source>
        <translation>Nabídky: Soubor, Zobrazit, Jazyk, Nastavení, Nápověda</translation>
    </message>
    <message>
        <location filename="../widgets/help_menu.cpp" line="70" />
        <source>Tab, Shift+Tab</source>
        <translation>Tab, Shift+Tab</translation>
    </message>
    <message>
        <location filename="../widgets/help_menu.cpp" line="70" />
        <source>The next or previous field or button</source>
        <translation>Další nebo předchozí pole či tlačítko</translation>
    </message>
    <message>
        <location filename="../widgets/help_menu.cpp" line="71" />
        <source>Space</source>
        <translation>Mezerník</translation>
    </message>
    <message>
        <location filename="../widgets/help_menu.cpp" line="71" />
        <source>Presses the focused button</source>
        <translation>Stiskne vybrané tlačítko</translation>
    </message>
    <message>
        <location filename="../widgets/help_menu.cpp" line="72" />
        <source>Y, N (in a confirmation)</source>
        <translation>A, N (v potvrzení)</translation>
    </message>
    <message>
        <location filename="../widgets/help_menu.cpp" line="72" />
        <source>Yes, No; Esc or Enter answers No (the default)</source>
        <translation>Ano, Ne; Esc nebo Enter odpoví Ne (výchozí)</translation>
    </message>
    <message>
        <location filename="../widgets/help_menu.cpp" line="75" />
        <source>&lt;h3&gt;Start&lt;/h3&gt;&lt;p&gt;The console starts on the embedded simulated cell, or on the robot with &lt;tt&gt;--robot HOST[:PORT]&lt;/tt&gt;. The banner at the top says whether the robot runs or is stopped. On the robot, run &lt;b&gt;Settings → Check connection…&lt;/b&gt; before the first move: nothing moves during the check. The stiffness editor offers the settings file used last; nothing is applied until you press Apply.&lt;/p&gt;</source>
        <translation>&lt;h3&gt;Spuštění&lt;/h3&gt;&lt;p&gt;Konzole se spouští s vestavěnou simulovanou buňkou, nebo s robotem pomocí &lt;tt&gt;--robot HOST[:PORT]&lt;/tt&gt;. Pruh nahoře ukazuje, zda robot běží, nebo je zastaven. U robotu před prvním pohybem spusťte &lt;b&gt;Nastavení → Zkontrolovat spojení…&lt;/b&gt;: během kontroly se nic nepohne. Editor tuhosti nabídne naposledy použitý soubor nastavení; nic se nepoužije, dokud nestisknete Použít.&lt;/p&gt;</translation>
    </message>
    <message>
        <location filename="../widgets/help_menu.cpp" line="80" />
        <source>&lt;h3&gt;Stop and acknowledge&lt;/h3&gt;&lt;p&gt;&lt;b&gt;SOFTWARE STOP (Esc)&lt;/b&gt; latches a stop: the arm holds. It is not the emergency stop: in danger use the smartPAD's or the cell's emergency stop. After any stop, release and reset the emergency stop, then press &lt;b&gt;Acknowledge&lt;/b&gt;. Nothing asked before the stop continues by itself.&lt;/p&gt;</source>
        <translation>&lt;h3&gt;Zastavení a potvrzení&lt;/h3&gt;&lt;p&gt;&lt;b&gt;SOFTWAROVÉ ZASTAVENÍ (Esc)&lt;/b&gt; zastaví a zastavení drží: rameno stojí. Není to nouzové zastavení: v nebezpečí použijte nouzové zastavení na smartPADu nebo v buňce. Po každém zastavení uvolněte a resetujte nouzové zastavení a stiskněte &lt;b&gt;Potvrdit&lt;/b&gt;. Nic, co bylo požadováno před zastavením, samo nepokračuje.&lt;/p&gt;</translation>
    </message>
    <message>
        <location filename="../widgets/help_menu.cpp" line="84" />
        <source>&lt;h3&gt;Experiments&lt;/h3&gt;&lt;p&gt;In &lt;b&gt;Motion and experiments&lt;/b&gt; choose a pose or an experiment. Parameters are checked as you type (a red field is out of range). &lt;b&gt;Move…&lt;/b&gt; and &lt;b&gt;Run…&lt;/b&gt; ask first, naming the target pose, its joints and the duration, and show the target in blue in the 3D view. &lt;b&gt;Abort&lt;/b&gt; holds the arm; the results go to the output folder (report.md, summary.json, samples.csv).&lt;/p&gt;</source>
        <translation>&lt;h3&gt;Experimenty&lt;/h3&gt;&lt;p&gt;V záložce &lt;b&gt;Pohyb a experimenty&lt;/b&gt; zvolte polohu nebo experiment. Parametry se kontrolují při psaní (červené pole je mimo rozsah). &lt;b&gt;Přesunout…&lt;/b&gt; a &lt;b&gt;Spustit…&lt;/b&gt; se nejdřív zeptají, uvedou cílovou polohu, její klouby a dobu trvání a cíl ukážou modře ve 3D pohledu. &lt;b&gt;Přerušit&lt;/b&gt; rameno zastaví; výsledky jsou ve výstupní složce (report.md, summary.json, samples.csv).&lt;/p&gt;</translation>
    </message>
    <message>
        <location filename="../widgets/help_menu.cpp" line="89" />
        <source>&lt;h3&gt;Calibration&lt;/h3&gt;&lt;p&gt;&lt;b&gt;Calibrate tool…&lt;/b&gt; measures the tool's mass, centre of mass and offsets. The wizard moves the arm pose by pose, each move confirmed with its target shown in blue. Keep the tool free: nothing may touch it. Save or Apply the result at the end.&lt;/p&gt;</source>
        <translation>&lt;h3&gt;Kalibrace&lt;/h3&gt;&lt;p&gt;&lt;b&gt;Kalibrovat nástroj…&lt;/b&gt; změří hmotnost nástroje, jeho těžiště a posuny. Průvodce přesouvá rameno z polohy do polohy, každý přesun potvrdíte a jeho cíl je zobrazen modře. Nástroj musí být volný: nic se ho nesmí dotýkat. Na konci výsledek uložte nebo použijte.&lt;/p&gt;</translation>
    </message>
    <message>
        <location filename="../widgets/help_menu.cpp" line="93" />
        <source>&lt;h3&gt;Cleaning&lt;/h3&gt;&lt;p&gt;In &lt;b&gt;Clean shoe&lt;/b&gt;, &lt;b&gt;Preview&lt;/b&gt; plans the strokes over the shoe (nothing moves). Starting asks with the strokes, the time and the force; the brush runs while the arm presses the shoe. The coverage is drawn green (brushed) and red. After a stop, acknowledge it and the console asks whether to resume.&lt;/p&gt;</source>
        <translation>&lt;h3&gt;Čištění&lt;/h3&gt;&lt;p&gt;V záložce &lt;b&gt;Čištění boty&lt;/b&gt; &lt;b&gt;Náhled&lt;/b&gt; naplánuje tahy po botě (nic se nepohne). Spuštění se zeptá s počtem tahů, dobou a silou; kartáč běží, zatímco rameno tlačí na botu. Pokrytí je vykresleno zeleně (vykartáčováno) a červeně. Po zastavení ho potvrďte a konzole se zeptá, zda pokračovat.&lt;/p&gt;</translation>
    </message>
    <message>
        <location filename="../widgets/help_menu.cpp" line="97" />
        <source>&lt;h3&gt;Recording&lt;/h3&gt;&lt;p&gt;In &lt;b&gt;Recording&lt;/b&gt; choose a folder and start: every control cycle goes to samples.csv, with meta.json beside it. Experiments and cleanings record their own runs as well.&lt;/p&gt;</source>
        <translation>&lt;h3&gt;Záznam&lt;/h3&gt;&lt;p&gt;V záložce &lt;b&gt;Záznam&lt;/b&gt; zvolte složku a spusťte: každý řídicí cyklus se zapíše do samples.csv, vedle něj meta.json. Experimenty a čištění zaznamenávají své běhy také samy.&lt;/p&gt;</translation>
    </message>
    <message>
        <location filename="../widgets/help_menu.cpp" line="101" />
        <source>Left drag</source>
        <translation>Tažení levým tlačítkem</translation>
    </message>
    <message>
        <location filename="../widgets/help_menu.cpp" line="101" />
        <source>Orbits the view around its centre</source>
        <translation>Otáčí pohledem kolem jeho středu</translation>
    </message>
    <message>
        <location filename="../widgets/help_menu.cpp" line="102" />
        <source>Right or middle drag</source>
        <translation>Tažení pravým nebo prostředním tlačítkem</translation>
    </message>
    <message>
        <location filename="../widgets/help_menu.cpp" line="102" />
        <source>Pans the view</source>
        <translation>Posouvá pohled</translation>
    </message>
    <message>
        <location filename="../widgets/help_menu.cpp" line="102" />
        <source>Wheel</source>
        <translation>Kolečko</translation>
    </message>
    <message>
        <location filename="../widgets/help_menu.cpp" line="102" />
        <source>Zooms in and out</source>
        <translation>Přibližuje a oddaluje</translation>
    </message>
    <message>
        <location filename="../widgets/help_menu.cpp" line="104" />
        <source>&lt;p&gt;The arm is drawn from the measured joints, the commanded arm as a translucent ghost, a target the console asks about in blue, and the external force as an arrow at the flange.&lt;/p&gt;</source>
        <translation>&lt;p&gt;Rameno je kresleno podle změřených kloubů, přikázané rameno jako průsvitný duch, cíl, na který se konzole ptá, modře a vnější síla jako šipka u příruby.&lt;/p&gt;</translation>
    </message>
    <message>
        <location filename="../widgets/help_menu.cpp" line="131" />
        <source>Close</source>
        <translation>Zavřít</translation>
    </message>
    <message>
        <location filename="../widgets/help_menu.cpp" line="143" />
        <source>&amp;Help</source>
        <translation>Nápo&amp;věda</translation>
    </message>
    <message>
        <location filename="../widgets/help_menu.cpp" line="144" />
        <source>Operator &amp;guide</source>
        <translation>&amp;Příručka operátora</translation>
    </message>
    <message>
        <location filename="../widgets/help_menu.cpp" line="145" />
        <source>&amp;Keyboard shortcuts</source>
        <translation>&amp;Klávesové zkratky</translation>
    </message>
    <message>
        <location filename="../widgets/help_menu.cpp" line="146" />
        <source>3D view: &amp;mouse controls</source>
        <translation>3D pohled: ovládání &amp;myší</translation>
    </message>
    <message>
        <location filename="../widgets/help_menu.cpp" line="147" />
        <source>&amp;About Capek Console</source>
        <translation>&amp;O programu Capek Console</translation>
    </message>
</context>
<context>
    <name>capek::console::MainWindow</name>
    <message>
        <location filename="../widgets/main_window.cpp" line="223" />
        <source>Capek Console — %1</source>
        <translation>Konzole Čapek — %1</translation>
    </message>
    <message>
        <location filename="../widgets/main_window.cpp" line="224" />
        <source>Main toolbar</source>
        <translation>Hlavní lišta</translation>
    </message>
    <message>
        <location filename="../widgets/main_window.cpp" line="225" />
        <source>SOFTWARE STOP (Esc)</source>
        <translation>SOFTWAROVÉ ZASTAVENÍ (Esc)</translation>
    </message>
    <message>
        <location filename="../widgets/main_window.cpp" line="226" />
        <source>Software stop: the console latches a stop; this is not the hardware emergency stop</source>
        <translation>Softwarové zastavení: konzole zastaví a zablokuje pohyb; nejde o hardwarové nouzové zastavení</translation>
    </message>
    <message>
        <location filename="../widgets/main_window.cpp" line="227" />
        <source>Acknowledge</source>
        <translation>Potvrdit</translation>
    </message>
    <message>
        <location filename="../widgets/main_window.cpp" line="229" />
        <source>3D view</source>
        <translation>3D pohled</translation>
    </message>
    <message>
        <location filename="../widgets/main_window.cpp" line="234" />
        <source>Recording</source>
        <translation>Záznam</translation>
    </message>
    <message>
        <location filename="../widgets/main_window.cpp" line="112" />
        <source>Open recording</source>
        <translation>Otevřít záznam</translation>
    </message>
    <message>
        <location filename="../widgets/main_window.cpp" line="113" />
        <source>Sample records (*.csv);;All files (*)</source>
        <translation>Záznamy vzorků (*.csv);;Všechny soubory (*)</translation>
    </message>
    <message>
        <location filename="../widgets/main_window.cpp" line="228" />
        <source>Safety</source>
        <translation>Bezpečnost</translation>
    </message>
    <message>
        <location filename="../widgets/main_window.cpp" line="230" />
        <source>Stiffness</source>
        <translation>Tuhost</translation>
    </message>
    <message>
        <location filename="../widgets/main_window.cpp" line="231" />
        <source>Experiments</source>
        <translation>Experimenty</translation>
    </message>
    <message>
        <location filename="../widgets/main_window.cpp" line="232" />
        <source>Cleaning</source>
        <translation>Čištění</translation>
    </message>
    <message>
        <location filename="../widgets/main_window.cpp" line="233" />
        <source>Brush</source>
        <translation>Kartáč</translation>
    </message>
    <message>
        <location filename="../widgets/main_window.cpp" line="235" />
        <source>Connection</source>
        <translation>Spojení</translation>
    </message>
    <message>
        <location filename="../widgets/main_window.cpp" line="236" />
        <source>&amp;File</source>
        <translation>&amp;Soubor</translation>
    </message>
    <message>
        <location filename="../widgets/main_window.cpp" line="237" />
        <source>&amp;Open recording…</source>
        <translation>&amp;Otevřít záznam…</translation>
    </message>
    <message>
        <location filename="../widgets/main_window.cpp" line="238" />
        <source>&amp;Quit</source>
        <translation>&amp;Konec</translation>
    </message>
    <message>
        <location filename="../widgets/main_window.cpp" line="239" />
        <source>&amp;View</source>
        <translation>&amp;Zobrazit</translation>
    </message>
    <message>
        <location filename="../widgets/main_window.cpp" line="240" />
        <source>&amp;Language</source>
        <translation>&amp;Jazyk</translation>
    </message>
    <message>
        <location filename="../widgets/main_window.cpp" line="241" />
        <source>&amp;Settings</source>
        <translation>&amp;Nastavení</translation>
    </message>
    <message>
        <location filename="../widgets/main_window.cpp" line="242" />
        <source>OpenGL plot series (from the next start)</source>
        <translation>Grafy přes OpenGL (od příštího spuštění)</translation>
    </message>
    <message>
        <location filename="../widgets/main_window.cpp" line="243" />
        <source>Check connection…</source>
        <translation>Zkontrolovat spojení…</translation>
    </message>
    <message>
        <location filename="../widgets/main_window.cpp" line="245" />
        <source>Over FRI only (--robot): a monitor-only check of the robot and its link</source>
        <translation>Jen přes FRI (--robot): kontrola robota a spojení bez pohybu</translation>
    </message>
    <message>
        <location filename="../widgets/main_window.cpp" line="246" />
        <source>A monitor-only check of the robot and its link before anything moves (nothing moves)</source>
        <translation>Kontrola robota a spojení před prvním pohybem (nic se nepohne)</translation>
    </message>
    <message>
        <location filename="../widgets/main_window.cpp" line="247" />
        <source>Calibrate tool…</source>
        <translation>Kalibrovat nástroj…</translation>
    </message>
    <message>
        <location filename="../widgets/main_window.cpp" line="248" />
        <source>Measure the tool's mass, centre of mass and offsets (the arm moves, after confirmation)</source>
        <translation>Změřit hmotnost, těžiště a offsety nástroje (rameno se pohybuje, po potvrzení)</translation>
    </message>
    <message>
        <location filename="../widgets/main_window.cpp" line="255" />
        <source>Settings %1</source>
        <translation>Nastavení %1</translation>
    </message>
    <message>
        <location filename="../widgets/main_window.cpp" line="258" />
        <source>Session t = %1 s</source>
        <translation>Relace t = %1 s</translation>
    </message>
    <message>
        <location filename="../widgets/main_window.cpp" line="259" />
        <source>The console session's clock; a console recording's t_s column is the same clock</source>
        <translation>Hodiny relace konzole; sloupec t_s záznamu z konzole běží podle týchž hodin</translation>
    </message>
    <message>
        <location filename="../widgets/main_window.cpp" line="261" />
        <source>● REC %1</source>
        <translation>● ZÁZNAM %1</translation>
    </message>
    <message>
        <location filename="../widgets/main_window.cpp" line="280" />
        <source>the recording to %1 is stopped</source>
        <translation>záznam do %1 se zastaví</translation>
    </message>
    <message>
        <location filename="../widgets/main_window.cpp" line="281" />
        <source>the experiment is aborted</source>
        <translation>experiment se přeruší</translation>
    </message>
    <message>
        <location filename="../widgets/main_window.cpp" line="282" />
        <source>the tool calibration is aborted</source>
        <translation>kalibrace nástroje se přeruší</translation>
    </message>
    <message>
        <location filename="../widgets/main_window.cpp" line="283" />
        <source>the shoe cleaning is aborted</source>
        <translation>čištění boty se přeruší</translation>
    </message>
    <message>
        <location filename="../widgets/main_window.cpp" line="380" />
        <source>Quit Capek Console?</source>
        <translation>Ukončit Capek Console?</translation>
    </message>
    <message>
        <location filename="../widgets/main_window.cpp" line="381" />
        <source>Quitting now: %1. The arm holds where it is when the console ends.

Quit anyway?</source>
        <translation>Ukončení teď: %1. Po ukončení konzole rameno zůstane stát, kde je.

Přesto ukončit?</translation>
    </message>
</context>
<context>
    <name>capek::console::PlotPanel</name>
    <message>
        <location filename="../widgets/plot_panel.cpp" line="212" />
        <source>Window</source>
        <translation>Okno</translation>
    </message>
    <message>
        <location filename="../widgets/plot_panel.cpp" line="213" />
        <source>Resume</source>
        <translation>Pokračovat</translation>
    </message>
    <message>
        <location filename="../widgets/plot_panel.cpp" line="213" />
        <source>Pause</source>
        <translation>Pozastavit</translation>
    </message>
    <message>
        <location filename="../widgets/plot_panel.cpp" line="214" />
        <source>PAUSED — the plots stand still at t = %1 s while the robot runs on; Resume follows it live</source>
        <translation>POZASTAVENO — grafy stojí na t = %1 s, robot ale běží dál; Pokračovat je opět ukáže živě</translation>
    </message>
    <message>
        <location filename="../widgets/plot_panel.cpp" line="217" />
        <source>Scroll back</source>
        <translation>Posun zpět</translation>
    </message>
    <message>
        <location filename="../widgets/plot_panel.cpp" line="218" />
        <source>How many seconds the plots show</source>
        <translation>Kolik sekund grafy ukazují</translation>
    </message>
    <message>
        <location filename="../widgets/plot_panel.cpp" line="219" />
        <source>Freezes the plots (control and recording go on); then scroll back</source>
        <translation>Zastaví grafy (řízení i záznam běží dál); pak se dá posouvat zpět</translation>
    </message>
    <message>
        <location filename="../widgets/plot_panel.cpp" line="220" />
        <source>Back in time while paused, in 0.1 s steps</source>
        <translation>Zpět v čase při pozastavení, po 0,1 s</translation>
    </message>
    <message>
        <location filename="../widgets/plot_panel.cpp" line="221" />
        <source>Wrench at the flange (tool-compensated) [N, Nm]</source>
        <translation>Síly a momenty na přírubě (kompenzace nástroje) [N, Nm]</translation>
    </message>
    <message>
        <location filename="../widgets/plot_panel.cpp" line="222" />
        <source>External joint torques τ_ext [Nm]</source>
        <translation>Vnější momenty v kloubech τ_ext [Nm]</translation>
    </message>
    <message>
        <location filename="../widgets/plot_panel.cpp" line="223" />
        <source>Joint positions [°]</source>
        <translation>Polohy kloubů [°]</translation>
    </message>
    <message>
        <location filename="../widgets/plot_panel.cpp" line="223" />
        <source>Deflection x_d (light) and p − r (dark) [mm]</source>
        <translation>Výchylka x_d (světle) a p − r (tmavě) [mm]</translation>
    </message>
    <message>
        <location filename="../widgets/plot_panel.cpp" line="224" />
        <source>Wrench</source>
        <translation>Síly</translation>
    </message>
    <message>
        <location filename="../widgets/plot_panel.cpp" line="224" />
        <source>τ_ext</source>
        <translation>τ_ext</translation>
    </message>
    <message>
        <location filename="../widgets/plot_panel.cpp" line="224" />
        <source>Deflection</source>
        <translation>Výchylka</translation>
    </message>
    <message>
        <location filename="../widgets/plot_panel.cpp" line="224" />
        <source>Joints</source>
        <translation>Klouby</translation>
    </message>
    <message>
        <location filename="../widgets/plot_panel.cpp" line="227" />
        <source>time [s]</source>
        <translation>čas [s]</translation>
    </message>
    <message>
        <location filename="../widgets/plot_panel.cpp" line="231" />
        <source>The curves this plot shows</source>
        <translation>Křivky, které tento graf ukazuje</translation>
    </message>
</context>
<context>
    <name>capek::console::RecordingPanel</name>
    <message>
        <location filename="../widgets/recording_panel.cpp" line="55" />
        <source>Recording folder</source>
        <translation>Složka záznamů</translation>
    </message>
    <message>
        <location filename="../widgets/recording_panel.cpp" line="102" />
        <source>Recording (CSV + meta.json)</source>
        <translation>Záznam (CSV + meta.json)</translation>
    </message>
    <message>
        <location filename="../widgets/recording_panel.cpp" line="103" />
        <source>Folder</source>
        <translation>Složka</translation>
    </message>
    <message>
        <location filename="../widgets/recording_panel.cpp" line="104" />
        <source>Browse…</source>
        <translation>Procházet…</translation>
    </message>
    <message>
        <location filename="../widgets/recording_panel.cpp" line="105" />
        <source>Each recording goes into a new subfolder of this one</source>
        <translation>Každý záznam jde do nové podsložky této složky</translation>
    </message>
    <message>
        <location filename="../widgets/recording_panel.cpp" line="106" />
        <source>Choose the folder</source>
        <translation>Vybrat složku</translation>
    </message>
    <message>
        <location filename="../widgets/recording_panel.cpp" line="107" />
        <source>Every sample into samples.csv, the run's settings into meta.json</source>
        <translation>Každý vzorek do samples.csv, nastavení běhu do meta.json</translation>
    </message>
    <message>
        <location filename="../widgets/recording_panel.cpp" line="108" />
        <source>Samples the recorder could not keep; anything but 0 means a gap in the file</source>
        <translation>Vzorky, které záznam nestihl uložit; cokoli jiného než 0 znamená mezeru v souboru</translation>
    </message>
    <message>
        <location filename="../widgets/recording_panel.cpp" line="115" />
        <source>Stop recording</source>
        <translation>Zastavit záznam</translation>
    </message>
    <message>
        <location filename="../widgets/recording_panel.cpp" line="115" />
        <source>Start recording</source>
        <translation>Spustit záznam</translation>
    </message>
    <message>
        <location filename="../widgets/recording_panel.cpp" line="116" />
        <source>Recording to %1</source>
        <translation>Zaznamenává se do %1</translation>
    </message>
    <message>
        <location filename="../widgets/recording_panel.cpp" line="117" />
        <source>Not recording</source>
        <translation>Nezaznamenává se</translation>
    </message>
    <message>
        <location filename="../widgets/recording_panel.cpp" line="117" />
        <source>Last recording: %1</source>
        <translation>Poslední záznam: %1</translation>
    </message>
    <message>
        <location filename="../widgets/recording_panel.cpp" line="118" />
        <source>Samples: %1</source>
        <translation>Vzorky: %1</translation>
    </message>
    <message>
        <location filename="../widgets/recording_panel.cpp" line="119" />
        <source>Drops: %1</source>
        <translation>Ztracené: %1</translation>
    </message>
    <message>
        <location filename="../widgets/recording_panel.cpp" line="121" />
        <source>File size: %1</source>
        <translation>Velikost souboru: %1</translation>
    </message>
</context>
<context>
    <name>capek::console::ReplayPlots</name>
    <message>
        <location filename="../widgets/replay_plots.cpp" line="90" />
        <source>Wrench at the flange (raw, no controller columns) [N, Nm]</source>
        <translation>Síla a moment na přírubě (surové, bez sloupců regulátoru) [N, Nm]</translation>
    </message>
    <message>
        <location filename="../widgets/replay_plots.cpp" line="91" />
        <source>Wrench at the flange (tool-compensated) [N, Nm]</source>
        <translation>Síly a momenty na přírubě (kompenzace nástroje) [N, Nm]</translation>
    </message>
    <message>
        <location filename="../widgets/replay_plots.cpp" line="92" />
        <source>External joint torques τ_ext [Nm]</source>
        <translation>Vnější momenty v kloubech τ_ext [Nm]</translation>
    </message>
    <message>
        <location filename="../widgets/replay_plots.cpp" line="93" />
        <source>Deflection x_d (light) and p − r (dark) [mm]</source>
        <translation>Výchylka x_d (světle) a p − r (tmavě) [mm]</translation>
    </message>
    <message>
        <location filename="../widgets/replay_plots.cpp" line="93" />
        <source>Joint positions [°]</source>
        <translation>Polohy kloubů [°]</translation>
    </message>
    <message>
        <location filename="../widgets/replay_plots.cpp" line="99" />
        <source>time [s]</source>
        <translation>čas [s]</translation>
    </message>
</context>
<context>
    <name>capek::console::ReplayWindow</name>
    <message>
        <location filename="../widgets/replay_window.cpp" line="171" />
        <source>Replay — %1</source>
        <translation>Přehrávání — %1</translation>
    </message>
    <message>
        <location filename="../widgets/replay_window.cpp" line="174" />
        <location filename="../widgets/replay_window.cpp" line="180" />
        <source>Opening %1…</source>
        <translation>Otevírá se %1…</translation>
    </message>
    <message>
        <location filename="../widgets/replay_window.cpp" line="212" />
        <source>Not opened: %1 has no rows</source>
        <translation>Neotevřeno: %1 nemá žádné řádky</translation>
    </message>
    <message>
        <location filename="../widgets/replay_window.cpp" line="212" />
        <source>Not opened: %1</source>
        <translation>Neotevřeno: %1</translation>
    </message>
    <message>
        <location filename="../widgets/replay_window.cpp" line="214" />
        <source>Opened up to the last good line (%1 rows kept): %2</source>
        <translation>Otevřeno po poslední dobrý řádek (ponecháno řádků: %1): %2</translation>
    </message>
    <message>
        <location filename="../widgets/replay_window.cpp" line="216" />
        <source>The last line was cut off and is left out: %1</source>
        <translation>Poslední řádek je useknutý a je vynechán: %1</translation>
    </message>
    <message>
        <location filename="../widgets/replay_window.cpp" line="229" />
        <source>Second recording not opened: %1</source>
        <translation>Druhý záznam neotevřen: %1</translation>
    </message>
    <message>
        <location filename="../widgets/replay_window.cpp" line="237" />
        <source>Second recording opened up to the last good line: %1</source>
        <translation>Druhý záznam otevřen po poslední dobrý řádek: %1</translation>
    </message>
    <message>
        <location filename="../widgets/replay_window.cpp" line="264" />
        <source>(a recording lacks this mark: at t = 0)</source>
        <translation>(jeden ze záznamů tuto značku nemá: v t = 0)</translation>
    </message>
    <message>
        <location filename="../widgets/replay_window.cpp" line="266" />
        <source>second: %1, shifted %2 s %3</source>
        <translation>druhý: %1, posunut o %2 s %3</translation>
    </message>
    <message>
        <location filename="../widgets/replay_window.cpp" line="338" />
        <source>t = %1 s / %2 s</source>
        <translation>t = %1 s / %2 s</translation>
    </message>
    <message>
        <location filename="../widgets/replay_window.cpp" line="343" />
        <source>row %1</source>
        <translation>řádek %1</translation>
    </message>
    <message>
        <location filename="../widgets/replay_window.cpp" line="344" />
        <source>brush on</source>
        <translation>kartáč zapnut</translation>
    </message>
    <message>
        <location filename="../widgets/replay_window.cpp" line="344" />
        <source>brush off</source>
        <translation>kartáč vypnut</translation>
    </message>
    <message>
        <location filename="../widgets/replay_window.cpp" line="345" />
        <source>E-STOP</source>
        <translation>NOUZOVÉ ZASTAVENÍ</translation>
    </message>
    <message>
        <location filename="../widgets/replay_window.cpp" line="346" />
        <source>fault %1</source>
        <translation>porucha %1</translation>
    </message>
    <message>
        <location filename="../widgets/replay_window.cpp" line="346" />
        <source>no fault</source>
        <translation>bez poruchy</translation>
    </message>
    <message>
        <location filename="../widgets/replay_window.cpp" line="384" />
        <location filename="../widgets/replay_window.cpp" line="396" />
        <source>nothing to export</source>
        <translation>není co exportovat</translation>
    </message>
    <message>
        <location filename="../widgets/replay_window.cpp" line="388" />
        <source>cannot write %1</source>
        <translation>nelze zapsat %1</translation>
    </message>
    <message>
        <location filename="../widgets/replay_window.cpp" line="408" />
        <source>Second recording</source>
        <translation>Druhý záznam</translation>
    </message>
    <message>
        <location filename="../widgets/replay_window.cpp" line="409" />
        <source>Sample records (*.csv);;All files (*)</source>
        <translation>Záznamy vzorků (*.csv);;Všechny soubory (*)</translation>
    </message>
    <message>
        <location filename="../widgets/replay_window.cpp" line="414" />
        <source>Export the visible range as PNG</source>
        <translation>Export viditelného úseku do PNG</translation>
    </message>
    <message>
        <location filename="../widgets/replay_window.cpp" line="415" />
        <source>PNG images (*.png)</source>
        <translation>Obrázky PNG (*.png)</translation>
    </message>
    <message>
        <location filename="../widgets/replay_window.cpp" line="418" />
        <source>Saved %1</source>
        <translation>Uloženo %1</translation>
    </message>
    <message>
        <location filename="../widgets/replay_window.cpp" line="418" />
        <location filename="../widgets/replay_window.cpp" line="428" />
        <source>Not saved: %1</source>
        <translation>Neuloženo: %1</translation>
    </message>
    <message>
        <location filename="../widgets/replay_window.cpp" line="422" />
        <source>Export the visible range as CSV</source>
        <translation>Export viditelného úseku do CSV</translation>
    </message>
    <message>
        <location filename="../widgets/replay_window.cpp" line="423" />
        <source>Sample records (*.csv)</source>
        <translation>Záznamy vzorků (*.csv)</translation>
    </message>
    <message>
        <location filename="../widgets/replay_window.cpp" line="427" />
        <source>Saved %1 rows to %2</source>
        <translation>Uloženo řádků: %1 do %2</translation>
    </message>
    <message>
        <location filename="../widgets/replay_window.cpp" line="457" />
        <source>Pause</source>
        <translation>Pozastavit</translation>
    </message>
    <message>
        <location filename="../widgets/replay_window.cpp" line="457" />
        <source>Play</source>
        <translation>Přehrát</translation>
    </message>
    <message>
        <location filename="../widgets/replay_window.cpp" line="458" />
        <source>Speed</source>
        <translation>Rychlost</translation>
    </message>
    <message>
        <location filename="../widgets/replay_window.cpp" line="459" />
        <source>Window</source>
        <translation>Okno</translation>
    </message>
    <message>
        <location filename="../widgets/replay_window.cpp" line="464" />
        <source>whole</source>
        <translation>celý</translation>
    </message>
    <message>
        <location filename="../widgets/replay_window.cpp" line="469" />
        <source>Second recording…</source>
        <translation>Druhý záznam…</translation>
    </message>
    <message>
        <location filename="../widgets/replay_window.cpp" line="470" />
        <source>aligned</source>
        <translation>zarovnat</translation>
    </message>
    <message>
        <location filename="../widgets/replay_window.cpp" line="471" />
        <source>at t = 0</source>
        <translation>v t = 0</translation>
    </message>
    <message>
        <location filename="../widgets/replay_window.cpp" line="471" />
        <source>at brush on</source>
        <translation>na zapnutí kartáče</translation>
    </message>
    <message>
        <location filename="../widgets/replay_window.cpp" line="471" />
        <source>at the first fault</source>
        <translation>na první poruchu</translation>
    </message>
    <message>
        <location filename="../widgets/replay_window.cpp" line="471" />
        <source>at the first e-stop</source>
        <translation>na první nouzové zastavení</translation>
    </message>
    <message>
        <location filename="../widgets/replay_window.cpp" line="473" />
        <source>3D view (replay)</source>
        <translation>3D pohled (přehrávání)</translation>
    </message>
    <message>
        <location filename="../widgets/replay_window.cpp" line="474" />
        <source>Recording</source>
        <translation>Záznam</translation>
    </message>
    <message>
        <location filename="../widgets/replay_window.cpp" line="475" />
        <source>Report</source>
        <translation>Zpráva</translation>
    </message>
    <message>
        <location filename="../widgets/replay_window.cpp" line="476" />
        <source>&amp;File</source>
        <translation>&amp;Soubor</translation>
    </message>
    <message>
        <location filename="../widgets/replay_window.cpp" line="477" />
        <source>Open a second recording…</source>
        <translation>Otevřít druhý záznam…</translation>
    </message>
    <message>
        <location filename="../widgets/replay_window.cpp" line="478" />
        <source>Export the visible range as PNG…</source>
        <translation>Exportovat viditelný úsek do PNG…</translation>
    </message>
    <message>
        <location filename="../widgets/replay_window.cpp" line="479" />
        <source>Export the visible range as CSV…</source>
        <translation>Exportovat viditelný úsek do CSV…</translation>
    </message>
    <message>
        <location filename="../widgets/replay_window.cpp" line="480" />
        <source>&amp;Close</source>
        <translation>&amp;Zavřít</translation>
    </message>
</context>
<context>
    <name>capek::console::SafetyPanel</name>
    <message>
        <location filename="../widgets/safety_panel.cpp" line="122" />
        <source>Safety state</source>
        <translation>Stav bezpečnosti</translation>
    </message>
    <message>
        <location filename="../widgets/safety_panel.cpp" line="123" />
        <source>smartPAD e-stop</source>
        <translation>Nouzové zastavení smartPADu</translation>
    </message>
    <message>
        <location filename="../widgets/safety_panel.cpp" line="124" />
        <source>External e-stop, channel A (signals 1, 2)</source>
        <translation>Externí nouzové zastavení, kanál A (signály 1, 2)</translation>
    </message>
    <message>
        <location filename="../widgets/safety_panel.cpp" line="125" />
        <source>External e-stop, channel B (signals 10, 11)</source>
        <translation>Externí nouzové zastavení, kanál B (signály 10, 11)</translation>
    </message>
    <message>
        <location filename="../widgets/safety_panel.cpp" line="126" />
        <source>Partner robot circuit</source>
        <translation>Okruh partnerského robotu</translation>
    </message>
    <message>
        <location filename="../widgets/safety_panel.cpp" line="127" />
        <source>Robot safety state</source>
        <translation>Bezpečnostní stav robotu</translation>
    </message>
    <message>
        <location filename="../widgets/safety_panel.cpp" line="128" />
        <source>Operation mode</source>
        <translation>Provozní režim</translation>
    </message>
    <message>
        <location filename="../widgets/safety_panel.cpp" line="129" />
        <source>Drives (A1…A7)</source>
        <translation>Pohony (A1…A7)</translation>
    </message>
    <message>
        <location filename="../widgets/safety_panel.cpp" line="130" />
        <source>Link session</source>
        <translation>Relace spojení</translation>
    </message>
    <message>
        <location filename="../widgets/safety_panel.cpp" line="131" />
        <source>Link quality</source>
        <translation>Kvalita spojení</translation>
    </message>
    <message>
        <location filename="../widgets/safety_panel.cpp" line="132" />
        <source>Supervisor (latched)</source>
        <translation>Dohled (zablokováno)</translation>
    </message>
    <message>
        <location filename="../widgets/safety_panel.cpp" line="133" />
        <source>Stop causes now</source>
        <translation>Příčiny zastavení nyní</translation>
    </message>
    <message>
        <location filename="../widgets/safety_panel.cpp" line="134" />
        <source>Simulated cell: hardware inputs</source>
        <translation>Simulovaná buňka: hardwarové vstupy</translation>
    </message>
    <message>
        <location filename="../widgets/safety_panel.cpp" line="135" />
        <source>Simulated cell: hardware inputs (not available over FRI)</source>
        <translation>Simulovaná buňka: hardwarové vstupy (přes FRI nedostupné)</translation>
    </message>
    <message>
        <location filename="../widgets/safety_panel.cpp" line="136" />
        <source>Press smartPAD e-stop</source>
        <translation>Stisknout e-stop smartPADu</translation>
    </message>
    <message>
        <location filename="../widgets/safety_panel.cpp" line="137" />
        <source>Open external channel A</source>
        <translation>Rozpojit externí kanál A</translation>
    </message>
    <message>
        <location filename="../widgets/safety_panel.cpp" line="138" />
        <source>Open external channel B</source>
        <translation>Rozpojit externí kanál B</translation>
    </message>
    <message>
        <location filename="../widgets/safety_panel.cpp" line="139" />
        <source>Press partner's e-stop</source>
        <translation>Stisknout e-stop partnera</translation>
    </message>
    <message>
        <location filename="../widgets/safety_panel.cpp" line="140" />
        <source>Jumper plug fitted (robots apart)</source>
        <translation>Propojka zasunuta (bez partnera)</translation>
    </message>
    <message>
        <location filename="../widgets/safety_panel.cpp" line="141" />
        <source>The stop's first cause, kept until Acknowledge</source>
        <translation>První příčina zastavení, drží se až do potvrzení</translation>
    </message>
    <message>
        <location filename="../widgets/safety_panel.cpp" line="142" />
        <source>What still stops the arm: Acknowledge succeeds once this is none</source>
        <translation>Co rameno stále zastavuje: potvrzení projde, až tu nebude nic</translation>
    </message>
    <message>
        <location filename="../widgets/safety_panel.cpp" line="143" />
        <source>As if the smartPAD's emergency stop were pressed</source>
        <translation>Jako by bylo stisknuto nouzové zastavení smartPADu</translation>
    </message>
    <message>
        <location filename="../widgets/safety_panel.cpp" line="144" />
        <source>As if the external e-stop's first circuit were open</source>
        <translation>Jako by byl rozpojen první okruh externího nouzového zastavení</translation>
    </message>
    <message>
        <location filename="../widgets/safety_panel.cpp" line="145" />
        <source>As if the external e-stop's second circuit were open</source>
        <translation>Jako by byl rozpojen druhý okruh externího nouzového zastavení</translation>
    </message>
    <message>
        <location filename="../widgets/safety_panel.cpp" line="146" />
        <source>As if the partner robot's emergency stop were pressed</source>
        <translation>Jako by bylo stisknuto nouzové zastavení partnerského robota</translation>
    </message>
    <message>
        <location filename="../widgets/safety_panel.cpp" line="147" />
        <source>Without the plug and without the cross-link the partner circuit is open</source>
        <translation>Bez propojky a bez vzájemného propojení robotů je okruh partnera rozpojen</translation>
    </message>
    <message>
        <location filename="../widgets/safety_panel.cpp" line="148" />
        <source>The I/O box's signals as the robot reports them, live</source>
        <translation>Signály I/O boxu, jak je robot právě hlásí</translation>
    </message>
    <message>
        <location filename="../widgets/safety_panel.cpp" line="149" />
        <source>I/O box (40 signals)</source>
        <translation>I/O box (40 signálů)</translation>
    </message>
    <message>
        <location filename="../widgets/safety_panel.cpp" line="150" />
        <source>No.</source>
        <translation>Č.</translation>
    </message>
    <message>
        <location filename="../widgets/safety_panel.cpp" line="150" />
        <source>Signal</source>
        <translation>Signál</translation>
    </message>
    <message>
        <location filename="../widgets/safety_panel.cpp" line="150" />
        <source>Value</source>
        <translation>Hodnota</translation>
    </message>
    <message>
        <location filename="../widgets/safety_panel.cpp" line="156" />
        <source>PRESSED</source>
        <translation>STISKNUTO</translation>
    </message>
    <message>
        <location filename="../widgets/safety_panel.cpp" line="156" />
        <source>released</source>
        <translation>uvolněno</translation>
    </message>
    <message>
        <location filename="../widgets/safety_panel.cpp" line="158" />
        <location filename="../widgets/safety_panel.cpp" line="164" />
        <source>OPEN (stop)</source>
        <translation>ROZPOJENO (stop)</translation>
    </message>
    <message>
        <location filename="../widgets/safety_panel.cpp" line="158" />
        <location filename="../widgets/safety_panel.cpp" line="164" />
        <source>closed</source>
        <translation>sepnuto</translation>
    </message>
    <message>
        <location filename="../widgets/safety_panel.cpp" line="163" />
        <source>jumper plug</source>
        <translation>propojka</translation>
    </message>
    <message>
        <location filename="../widgets/safety_panel.cpp" line="163" />
        <source>cross-link</source>
        <translation>křížové propojení</translation>
    </message>
    <message>
        <location filename="../widgets/safety_panel.cpp" line="174" />
        <source>all %1</source>
        <translation>všechny %1</translation>
    </message>
    <message>
        <location filename="../widgets/safety_panel.cpp" line="185" />
        <location filename="../widgets/safety_panel.cpp" line="186" />
        <source>none</source>
        <translation>žádné</translation>
    </message>
</context>
<context>
    <name>capek::console::SettingsEditor</name>
    <message>
        <location filename="../widgets/settings_editor.cpp" line="172" />
        <location filename="../widgets/settings_editor.cpp" line="175" />
        <location filename="../widgets/settings_editor.cpp" line="186" />
        <source>Load controller settings</source>
        <translation>Načíst nastavení regulátoru</translation>
    </message>
    <message>
        <location filename="../widgets/settings_editor.cpp" line="173" />
        <source>YAML (*.yaml *.yml);;All files (*)</source>
        <translation>YAML (*.yaml *.yml);;Všechny soubory (*)</translation>
    </message>
    <message>
        <location filename="../widgets/settings_editor.cpp" line="178" />
        <location filename="../widgets/settings_editor.cpp" line="181" />
        <source>Save controller settings</source>
        <translation>Uložit nastavení regulátoru</translation>
    </message>
    <message>
        <location filename="../widgets/settings_editor.cpp" line="179" />
        <source>YAML (*.yaml *.yml)</source>
        <translation>YAML (*.yaml *.yml)</translation>
    </message>
    <message>
        <location filename="../widgets/settings_editor.cpp" line="267" />
        <source>Compliance controller</source>
        <translation>Regulátor poddajnosti</translation>
    </message>
    <message>
        <location filename="../widgets/settings_editor.cpp" line="268" />
        <source>Mode</source>
        <translation>Režim</translation>
    </message>
    <message>
        <location filename="../widgets/settings_editor.cpp" line="269" />
        <source>thesis (joint P regulator)</source>
        <translation>podle práce (P regulátor kloubů)</translation>
    </message>
    <message>
        <location filename="../widgets/settings_editor.cpp" line="270" />
        <source>robust (Cartesian admittance)</source>
        <translation>robustní (kartézská admitance)</translation>
    </message>
    <message>
        <location filename="../widgets/settings_editor.cpp" line="271" />
        <source>Stiffness K (x y z | rx ry rz)</source>
        <translation>Tuhost K (x y z | rx ry rz)</translation>
    </message>
    <message>
        <location filename="../widgets/settings_editor.cpp" line="271" />
        <source>Joint gains K_p (A1…A7)</source>
        <translation>Zesílení kloubů K_p (A1…A7)</translation>
    </message>
    <message>
        <location filename="../widgets/settings_editor.cpp" line="272" />
        <source>Virtual mass M (robust mode)</source>
        <translation>Virtuální hmotnost M (robustní režim)</translation>
    </message>
    <message>
        <location filename="../widgets/settings_editor.cpp" line="272" />
        <source>Damping ratio ζ (robust mode)</source>
        <translation>Poměrný útlum ζ (robustní režim)</translation>
    </message>
    <message>
        <location filename="../widgets/settings_editor.cpp" line="273" />
        <source>Force reference F_ref</source>
        <translation>Žádaná síla F_ref</translation>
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
        <translation>práce: P regulátor kloubů z bakalářské práce; robustní: kartézská admitance, stabilní při jakékoli tuhosti</translation>
    </message>
    <message>
        <location filename="../widgets/settings_editor.cpp" line="278" />
        <source>Send these settings to the control loop, which takes them at its next cycle</source>
        <translation>Pošle toto nastavení řídicí smyčce, která ho převezme v příštím cyklu</translation>
    </message>
    <message>
        <location filename="../widgets/settings_editor.cpp" line="279" />
        <source>Back to the settings the loop runs with</source>
        <translation>Zpět na nastavení, se kterým smyčka běží</translation>
    </message>
    <message>
        <location filename="../widgets/settings_editor.cpp" line="280" />
        <source>Read settings from a YAML file into the editor; nothing is applied until Apply</source>
        <translation>Načte nastavení ze souboru YAML do editoru; nic se nepoužije, dokud nestisknete Použít</translation>
    </message>
    <message>
        <location filename="../widgets/settings_editor.cpp" line="281" />
        <source>Write the editor's settings to a YAML file</source>
        <translation>Zapíše nastavení z editoru do souboru YAML</translation>
    </message>
    <message>
        <location filename="../widgets/settings_editor.cpp" line="282" />
        <source>Apply</source>
        <translation>Použít</translation>
    </message>
    <message>
        <location filename="../widgets/settings_editor.cpp" line="283" />
        <source>Revert</source>
        <translation>Vrátit</translation>
    </message>
    <message>
        <location filename="../widgets/settings_editor.cpp" line="284" />
        <source>Load…</source>
        <translation>Načíst…</translation>
    </message>
    <message>
        <location filename="../widgets/settings_editor.cpp" line="285" />
        <source>Save…</source>
        <translation>Uložit…</translation>
    </message>
    <message>
        <location filename="../widgets/settings_editor.cpp" line="286" />
        <source>Last used: %1</source>
        <translation>Naposledy použito: %1</translation>
    </message>
    <message>
        <location filename="../widgets/settings_editor.cpp" line="288" />
        <source>Load</source>
        <translation>Načíst</translation>
    </message>
    <message>
        <location filename="../widgets/settings_editor.cpp" line="289" />
        <source>Load it into the editor; the loop keeps its settings until Apply</source>
        <translation>Načte ho do editoru; smyčka si ponechá své nastavení až do Použít</translation>
    </message>
    <message>
        <location filename="../widgets/settings_editor.cpp" line="290" />
        <source>Dismiss</source>
        <translation>Zavřít nabídku</translation>
    </message>
    <message>
        <location filename="../widgets/settings_editor.cpp" line="291" />
        <location filename="../widgets/settings_editor.cpp" line="421" />
        <source>Applied at t = %1 s</source>
        <translation>Použito v čase t = %1 s</translation>
    </message>
    <message>
        <location filename="../widgets/settings_editor.cpp" line="297" />
        <source>stiffness %1</source>
        <translation>tuhost %1</translation>
    </message>
    <message>
        <location filename="../widgets/settings_editor.cpp" line="298" />
        <source>joint gain K_p A%1</source>
        <translation>zesílení kloubu K_p A%1</translation>
    </message>
    <message>
        <location filename="../widgets/settings_editor.cpp" line="299" />
        <source>virtual mass %1</source>
        <translation>virtuální hmotnost %1</translation>
    </message>
    <message>
        <location filename="../widgets/settings_editor.cpp" line="300" />
        <source>damping ratio %1</source>
        <translation>poměrné tlumení %1</translation>
    </message>
    <message>
        <location filename="../widgets/settings_editor.cpp" line="301" />
        <source>force reference %1</source>
        <translation>požadovaná síla %1</translation>
    </message>
    <message>
        <location filename="../widgets/settings_editor.cpp" line="308" />
        <source>How hard the tool resists being pushed on this axis (robust mode): lower is softer</source>
        <translation>Jak silně se nástroj brání zatlačení v této ose (robustní režim): nižší je poddajnější</translation>
    </message>
    <message>
        <location filename="../widgets/settings_editor.cpp" line="310" />
        <source>The joint's position gain in the thesis's regulator (thesis mode): higher follows the force faster</source>
        <translation>Polohové zesílení kloubu v regulátoru z práce (režim práce): vyšší sleduje sílu rychleji</translation>
    </message>
    <message>
        <location filename="../widgets/settings_editor.cpp" line="312" />
        <source>The admittance's virtual mass on this axis (robust mode): lower reacts faster</source>
        <translation>Virtuální hmotnost admitance v této ose (robustní režim): nižší reaguje rychleji</translation>
    </message>
    <message>
        <location filename="../widgets/settings_editor.cpp" line="314" />
        <source>The damping ratio on this axis (robust mode): 1 settles without overshoot</source>
        <translation>Poměrný útlum v této ose (robustní režim): 1 se ustálí bez překmitu</translation>
    </message>
    <message>
        <location filename="../widgets/settings_editor.cpp" line="316" />
        <source>The force or torque the tool is held at on this axis</source>
        <translation>Síla nebo moment, na kterém je nástroj v této ose držen</translation>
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
        <translation>%1: musí být konečné číslo</translation>
    </message>
    <message>
        <location filename="../widgets/settings_editor.cpp" line="335" />
        <source>%1: %2 is above the maximum %3</source>
        <translation>%1: %2 je nad maximem %3</translation>
    </message>
    <message>
        <location filename="../widgets/settings_editor.cpp" line="336" />
        <source>%1: %2 is below the minimum %3</source>
        <translation>%1: %2 je pod minimem %3</translation>
    </message>
    <message>
        <location filename="../widgets/settings_editor.cpp" line="360" />
        <source>%1: '%2' is not a number</source>
        <translation>%1: „%2“ není číslo</translation>
    </message>
    <message>
        <location filename="../widgets/settings_editor.cpp" line="386" />
        <source>Problems (%1): fix them to apply</source>
        <translation>Chyby (%1): opravte je, pak lze použít</translation>
    </message>
    <message>
        <location filename="../widgets/settings_editor.cpp" line="405" />
        <source>Not applied</source>
        <translation>Nepoužito</translation>
    </message>
    <message>
        <location filename="../widgets/settings_editor.cpp" line="411" />
        <source>Applying…</source>
        <translation>Používá se…</translation>
    </message>
    <message>
        <location filename="../widgets/settings_editor.cpp" line="425" />
        <source>Active settings: %1 — edited: %2 (not applied)</source>
        <translation>Aktivní nastavení: %1 — upravené: %2 (nepoužito)</translation>
    </message>
    <message>
        <location filename="../widgets/settings_editor.cpp" line="426" />
        <source>Active settings: %1</source>
        <translation>Aktivní nastavení: %1</translation>
    </message>
    <message>
        <location filename="../widgets/settings_editor.cpp" line="445" />
        <source>the edited settings are not valid: %1</source>
        <translation>upravené nastavení není platné: %1</translation>
    </message>
</context>
<context>
    <name>capek::console::StopBanner</name>
    <message>
        <location filename="../widgets/stop_banner.cpp" line="72" />
        <source>Acknowledge</source>
        <translation>Potvrdit</translation>
    </message>
    <message>
        <location filename="../widgets/stop_banner.cpp" line="73" />
        <source>Clears a latched stop once its cause is gone (resets the cabinet first)</source>
        <translation>Zruší zablokované zastavení, jakmile pomine příčina (nejprve resetuje rozvaděč)</translation>
    </message>
    <message>
        <location filename="../widgets/stop_banner.cpp" line="109" />
        <source>Datagrams refused: %1</source>
        <translation>Odmítnuté datagramy: %1</translation>
    </message>
    <message>
        <location filename="../widgets/stop_banner.cpp" line="105" />
        <source>WAITING for the robot's FRI session</source>
        <translation>ČEKÁ na relaci FRI robotu</translation>
    </message>
    <message>
        <location filename="../widgets/stop_banner.cpp" line="92" />
        <source>T1: the flange at most %1 mm/s</source>
        <translation>T1: příruba nejvýše %1 mm/s</translation>
    </message>
    <message>
        <location filename="../widgets/stop_banner.cpp" line="99" />
        <source>REFUSED: the robot's FRI period is %1 ms, at which the console's settings are not valid</source>
        <translation>ODMÍTNUTO: perioda FRI robotu je %1 ms a nastavení konzole pro ni neplatí</translation>
    </message>
    <message>
        <location filename="../widgets/stop_banner.cpp" line="101" />
        <source>Nothing is commanded: the robot is answered with its own position. %1. Change the settings, or the FRI application's send period, and start it again.</source>
        <translation>Nic se neřídí: robotu se odpovídá jeho vlastní polohou. %1. Změňte nastavení nebo periodu odesílání aplikace FRI a spusťte ji znovu.</translation>
    </message>
    <message>
        <location filename="../widgets/stop_banner.cpp" line="106" />
        <source>Start the FRI application on the smartPAD; nothing moves until it is commanding</source>
        <translation>Spusťte aplikaci FRI na smartPADu; nic se nepohne, dokud neřídí</translation>
    </message>
    <message>
        <location filename="../widgets/stop_banner.cpp" line="112" />
        <source>WAITING FOR CONFIRMATION: %1</source>
        <translation>ČEKÁ SE NA POTVRZENÍ: %1</translation>
    </message>
    <message>
        <location filename="../widgets/stop_banner.cpp" line="115" />
        <source>Nothing new starts until you answer the question; what runs goes on meanwhile</source>
        <translation>Dokud na otázku neodpovíte, nic nového se nespustí; co běží, běží dál</translation>
    </message>
    <message>
        <location filename="../widgets/stop_banner.cpp" line="119" />
        <source>STOPPED: %1</source>
        <translation>ZASTAVENO: %1</translation>
    </message>
    <message>
        <location filename="../widgets/stop_banner.cpp" line="127" />
        <source>No cause remains: Acknowledge lets motion resume</source>
        <translation>Žádná příčina nezbývá: po potvrzení se lze znovu pohybovat</translation>
    </message>
    <message>
        <location filename="../widgets/stop_banner.cpp" line="128" />
        <source>Acknowledge refused: %1</source>
        <translation>Potvrzení odmítnuto: %1</translation>
    </message>
    <message>
        <location filename="../widgets/stop_banner.cpp" line="129" />
        <source>Present now: %1</source>
        <translation>Nyní trvá: %1</translation>
    </message>
    <message>
        <location filename="../widgets/stop_banner.cpp" line="135" />
        <source>the simulated cabinet's stop, which Acknowledge resets first</source>
        <translation>zastavení simulovaného rozvaděče, které potvrzení nejdřív zruší</translation>
    </message>
    <message>
        <location filename="../widgets/stop_banner.cpp" line="137" />
        <source>Latched at %1 s: %2</source>
        <translation>Zablokováno v %1 s: %2</translation>
    </message>
    <message>
        <location filename="../widgets/stop_banner.cpp" line="139" />
        <source>Latched: %1</source>
        <translation>Zablokováno: %1</translation>
    </message>
    <message>
        <location filename="../widgets/stop_banner.cpp" line="142" />
        <source>RUNNING — shoe cleaning in progress</source>
        <translation>BĚŽÍ — probíhá čištění boty</translation>
    </message>
    <message>
        <location filename="../widgets/stop_banner.cpp" line="143" />
        <source>Software stop (Esc) stops it; after the Acknowledge you are asked whether to resume</source>
        <translation>Softwarové zastavení (Esc) je zastaví; po potvrzení zastavení přijde dotaz, zda pokračovat</translation>
    </message>
    <message>
        <location filename="../widgets/stop_banner.cpp" line="145" />
        <source>RUNNING — experiment in progress</source>
        <translation>CHOD — probíhá experiment</translation>
    </message>
    <message>
        <location filename="../widgets/stop_banner.cpp" line="146" />
        <location filename="../widgets/stop_banner.cpp" line="149" />
        <source>Software stop (Esc) aborts it</source>
        <translation>Softwarové zastavení (Esc) jej přeruší</translation>
    </message>
    <message>
        <location filename="../widgets/stop_banner.cpp" line="148" />
        <source>RUNNING — tool calibration in progress</source>
        <translation>CHOD — probíhá kalibrace nástroje</translation>
    </message>
    <message>
        <location filename="../widgets/stop_banner.cpp" line="151" />
        <source>RUNNING — moving to %1, %2 s left</source>
        <translation>CHOD — přesun do %1, zbývá %2 s</translation>
    </message>
    <message>
        <location filename="../widgets/stop_banner.cpp" line="152" />
        <source>Software stop (Esc) stops the arm where it is</source>
        <translation>Softwarové zastavení (Esc) zastaví rameno, kde je</translation>
    </message>
    <message>
        <location filename="../widgets/stop_banner.cpp" line="153" />
        <source>A question is open: %1</source>
        <translation>Otevřená otázka: %1</translation>
    </message>
    <message>
        <location filename="../widgets/stop_banner.cpp" line="156" />
        <source>RUNNING — motion allowed</source>
        <translation>CHOD — pohyb povolen</translation>
    </message>
    <message>
        <location filename="../widgets/stop_banner.cpp" line="157" />
        <source>No stop latched</source>
        <translation>Žádné zablokované zastavení</translation>
    </message>
    <message>
        <location filename="../widgets/stop_banner.cpp" line="160" />
        <source>smartPAD e-stop pressed</source>
        <translation>nouzové zastavení smartPADu stisknuto</translation>
    </message>
    <message>
        <location filename="../widgets/stop_banner.cpp" line="161" />
        <source>external e-stop open</source>
        <translation>externí nouzové zastavení rozpojeno</translation>
    </message>
    <message>
        <location filename="../widgets/stop_banner.cpp" line="162" />
        <source>partner circuit open</source>
        <translation>okruh partnera rozpojen</translation>
    </message>
    <message>
        <location filename="../widgets/stop_banner.cpp" line="166" />
        <source>cabinet: %1</source>
        <translation>rozvaděč: %1</translation>
    </message>
    <message>
        <location filename="../widgets/stop_banner.cpp" line="167" />
        <source>Hardware e-stops: all released</source>
        <translation>Hardwarová nouzová zastavení: všechna uvolněna</translation>
    </message>
    <message>
        <location filename="../widgets/stop_banner.cpp" line="168" />
        <source>Hardware: %1</source>
        <translation>Hardware: %1</translation>
    </message>
    <message>
        <location filename="../widgets/stop_banner.cpp" line="178" />
        <source>● Recording to %1 — %2, %3 samples, %4 dropped</source>
        <translation>● Záznam do %1 — %2, %3 vzorků, %4 ztracených</translation>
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
        <location filename="../widgets/timing_panel.cpp" line="58" />
        <source>The time the console takes for one cycle: control and publishing</source>
        <translation>Čas, který konzole potřebuje na jeden cyklus: řízení a předání dat</translation>
    </message>
    <message>
        <location filename="../widgets/timing_panel.cpp" line="59" />
        <source>How far the interval between two states is from the period</source>
        <translation>O kolik se interval mezi dvěma stavy liší od periody</translation>
    </message>
    <message>
        <location filename="../widgets/timing_panel.cpp" line="60" />
        <source>From a datagram's arrival to the reply sent</source>
        <translation>Od příchodu datagramu po odeslání odpovědi</translation>
    </message>
    <message>
        <location filename="../widgets/timing_panel.cpp" line="61" />
        <source>The display's own copy: its drops affect neither control nor recording</source>
        <translation>Vlastní kopie pro zobrazení: její ztráty neovlivní řízení ani záznam</translation>
    </message>
    <message>
        <location filename="../widgets/timing_panel.cpp" line="72" />
        <source>simulated cell, paced to the wall clock</source>
        <translation>simulovaná buňka, v reálném čase</translation>
    </message>
    <message>
        <location filename="../widgets/timing_panel.cpp" line="73" />
        <source>simulated cell, as fast as it runs</source>
        <translation>simulovaná buňka, tak rychle, jak stíhá</translation>
    </message>
    <message>
        <location filename="../widgets/timing_panel.cpp" line="74" />
        <source>Connected to: %1 (%2)</source>
        <translation>Připojeno k: %1 (%2)</translation>
    </message>
    <message>
        <location filename="../widgets/timing_panel.cpp" line="76" />
        <source>Period: %1 ms</source>
        <translation>Perioda: %1 ms</translation>
    </message>
    <message>
        <location filename="../widgets/timing_panel.cpp" line="77" />
        <source>Period: %1 ms (the robot's FRI period, followed)</source>
        <translation>Perioda: %1 ms (perioda FRI robotu, sledovaná)</translation>
    </message>
    <message>
        <location filename="../widgets/timing_panel.cpp" line="79" />
        <source>Cycle cost: median %1 µs, p99 %2 µs</source>
        <translation>Doba cyklu: medián %1 µs, p99 %2 µs</translation>
    </message>
    <message>
        <location filename="../widgets/timing_panel.cpp" line="82" />
        <source>Cycle jitter: median %1 µs, p99 %2 µs</source>
        <translation>Kolísání cyklu: medián %1 µs, p99 %2 µs</translation>
    </message>
    <message>
        <location filename="../widgets/timing_panel.cpp" line="90" />
        <source>Session: %1, quality %2</source>
        <translation>Relace: %1, kvalita %2</translation>
    </message>
    <message>
        <location filename="../widgets/timing_panel.cpp" line="91" />
        <source>Session: none — waiting for the robot (%1 lost so far)</source>
        <translation>Relace: žádná — čeká se na robot (dosud ztraceno %1×)</translation>
    </message>
    <message>
        <location filename="../widgets/timing_panel.cpp" line="93" />
        <source>Reply latency: p50 %1 µs, p99.9 %2 µs (%3 replies, %4 late, %5 dropped)</source>
        <translation>Latence odpovědi: p50 %1 µs, p99,9 %2 µs (%3 odpovědí, %4 pozdě, %5 zahozeno)</translation>
    </message>
    <message>
        <location filename="../widgets/timing_panel.cpp" line="100" />
        <source>Reply latency: — (no reply yet)</source>
        <translation>Latence odpovědi: — (zatím žádná odpověď)</translation>
    </message>
    <message>
        <location filename="../widgets/timing_panel.cpp" line="102" />
        <source>Session: embedded, always commanding</source>
        <translation>Relace: vestavěná, vždy řídí</translation>
    </message>
    <message>
        <location filename="../widgets/timing_panel.cpp" line="103" />
        <source>Link latency: — (embedded simulation, no network)</source>
        <translation>Zpoždění spojení: — (vestavěná simulace, bez sítě)</translation>
    </message>
    <message>
        <location filename="../widgets/timing_panel.cpp" line="105" />
        <source>GUI: drains every %1 ms, %2 samples dropped by the GUI ring</source>
        <translation>GUI: vybírá každých %1 ms, %2 vzorků ztraceno v kruhu GUI</translation>
    </message>
</context>
<context>
    <name>main</name>
    <message>
        <location filename="../app/capek-console/main.cpp" line="86" />
        <source>Capek Console cannot start</source>
        <translation>Capek Console nelze spustit</translation>
    </message>
    <message>
        <location filename="../app/capek-console/main.cpp" line="88" />
        <source>The start options are listed by capek-console --help.</source>
        <translation>Volby spuštění vypíše capek-console --help.</translation>
    </message>
    <message>
        <location filename="../app/capek-console/main.cpp" line="104" />
        <source>expected a number in [%1, %2], got '%3'</source>
        <translation>očekáváno číslo v rozsahu [%1, %2], zadáno „%3“</translation>
    </message>
    <message>
        <location filename="../app/capek-console/main.cpp" line="163" />
        <source>unexpected argument (see --help)</source>
        <translation>nečekaný argument (viz --help)</translation>
    </message>
    <message>
        <location filename="../app/capek-console/main.cpp" line="166" />
        <source>embedded simulated cell</source>
        <translation>vestavěná simulovaná buňka</translation>
    </message>
    <message>
        <location filename="../app/capek-console/main.cpp" line="168" />
        <location filename="../app/capek-console/main.cpp" line="170" />
        <source>only with --robot</source>
        <translation>jen s --robot</translation>
    </message>
    <message>
        <location filename="../app/capek-console/main.cpp" line="176" />
        <source>expected HOST[:PORT] with a port in 1…65535, got '%1'</source>
        <translation>očekáváno HOST[:PORT] s portem 1…65535, zadáno „%1“</translation>
    </message>
    <message>
        <location filename="../widgets/texts.cpp" line="168" />
        <location filename="../app/capek-console/main.cpp" line="189" />
        <source>robot %1 over FRI %2</source>
        <translation>robot %1 přes FRI %2</translation>
    </message>
    <message>
        <location filename="../widgets/texts.cpp" line="167" />
        <location filename="../app/capek-console/main.cpp" line="191" />
        <source>robot %1 over FRI</source>
        <translation>robot %1 přes FRI</translation>
    </message>
    <message>
        <location filename="../app/capek-console/main.cpp" line="200" />
        <source>expected en or cs, got '%1'</source>
        <translation>očekáváno en nebo cs, zadáno „%1“</translation>
    </message>
    <message>
        <location filename="../app/capek-console/main.cpp" line="208" />
        <source>expected one of %1, got '%2'</source>
        <translation>očekáváno jedno z %1, zadáno „%2“</translation>
    </message>
</context>
</TS>