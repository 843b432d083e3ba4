<?xml version='1.0' encoding='utf-8'?>
<TS version="2.1" language="cs_CZ">
<context>
    <name>Replay</name>
    <message>
        <source>%1: no samples.csv in this folder</source>
        <translation>%1: v této složce není samples.csv</translation>
    </message>
    <message>
        <source>%1: no samples.csv, and %2 other CSV files: open one of them</source>
        <translation>%1: není tu samples.csv, ale %2 jiné soubory CSV: otevřete jeden z nich</translation>
    </message>
    <message>
        <source>%1: no such file or folder</source>
        <translation>%1: takový soubor ani složka neexistuje</translation>
    </message>
    <message>
        <source>no meta.json beside the CSV: settings, tool and fault codes unknown</source>
        <translation>vedle CSV není meta.json: nastavení, nástroj a kódy poruch nejsou známy</translation>
    </message>
</context>
<context>
    <name>ReplayInfo</name>
    <message>
        <source>File</source>
        <translation>Soubor</translation>
    </message>
    <message>
        <source>CSV</source>
        <translation>CSV</translation>
    </message>
    <message>
        <source>Rows</source>
        <translation>Řádky</translation>
    </message>
    <message>
        <source>Time</source>
        <translation>Čas</translation>
    </message>
    <message>
        <source>%1 s to %2 s</source>
        <translation>%1 s až %2 s</translation>
    </message>
    <message>
        <source>Columns</source>
        <translation>Sloupce</translation>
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
        <translation>Začátek (UTC)</translation>
    </message>
    <message>
        <source>Command line</source>
        <translation>Příkazový řádek</translation>
    </message>
    <message>
        <source>Period</source>
        <translation>Perioda</translation>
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
        <translation>Nástroj</translation>
    </message>
    <message>
        <source>Controller mode</source>
        <translation>Režim regulátoru</translation>
    </message>
    <message>
        <source>none</source>
        <translation>žádné</translation>
    </message>
    <message>
        <source>Random seed</source>
        <translation>Náhodné semínko</translation>
    </message>
    <message>
        <source>Parameters</source>
        <translation>Parametry</translation>
    </message>
    <message>
        <source>Fault codes</source>
        <translation>Kódy poruch</translation>
    </message>
    <message>
        <source>Settings</source>
        <translation>Nastavení</translation>
    </message>
</context>
<context>
    <name>TargetText</name>
    <message>
        <source>Target: %1</source>
        <translation>Cíl: %1</translation>
    </message>
    <message>
        <source>Target: %1 — %2</source>
        <translation>Cíl: %1 — %2</translation>
    </message>
    <message>
        <source>Duration: %1</source>
        <translation>Doba: %1</translation>
    </message>
    <message>
        <source>The target is shown in blue in the 3D view.</source>
        <translation>Cíl je modře zobrazen ve 3D pohledu.</translation>
    </message>
</context>
<context>
    <name>Texts</name>
    <message>
        <source>no stop</source>
        <translation>bez zastavení</translation>
    </message>
    <message>
        <source>software stop pressed on the console</source>
        <translation>na konzoli stisknuto softwarové zastavení</translation>
    </message>
    <message>
        <source>smartPAD e-stop pressed</source>
        <translation>nouzové zastavení smartPADu stisknuto</translation>
    </message>
    <message>
        <source>external e-stop channels A and B open</source>
        <translation>externí nouzové zastavení: rozpojeny kanály A i B</translation>
    </message>
    <message>
        <source>external channel A open</source>
        <translation>externí kanál A rozpojen</translation>
    </message>
    <message>
        <source>external channel B open</source>
        <translation>externí kanál B rozpojen</translation>
    </message>
    <message>
        <source>partner robot's e-stop pressed, or the jumper plug removed</source>
        <translation>stisknuto nouzové zastavení partnerského robota, nebo vytažena propojka</translation>
    </message>
    <message>
        <source>robot controller in %1</source>
        <translation>řídicí jednotka robota: %1</translation>
    </message>
    <message>
        <source>drives not all on (%1 %2)</source>
        <translation>pohony nejsou všechny zapnuté (%1 %2)</translation>
    </message>
    <message>
        <source>link to the robot lost: no state since the session ended</source>
        <translation>spojení s robotem ztraceno: od konce relace nepřišel žádný stav</translation>
    </message>
    <message>
        <source>invalid measurement %1</source>
        <translation>neplatné měření %1</translation>
    </message>
    <message>
        <source>the controller computed an invalid command %1</source>
        <translation>regulátor vypočítal neplatný povel %1</translation>
    </message>
    <message>
        <source>control period %1 s is not valid</source>
        <translation>perioda řízení %1 s není platná</translation>
    </message>
    <message>
        <source>command step of %1 is %2, more than its velocity limit allows (%3)</source>
        <translation>krok povelu kloubu %1 je %2, víc, než dovoluje jeho mez rychlosti (%3)</translation>
    </message>
    <message>
        <source>%1 commanded to %2, outside its range %3 to %4</source>
        <translation>%1 má povel na %2, mimo svůj rozsah %3 až %4</translation>
    </message>
    <message>
        <source>%1 at %2, within %3 of its limit %4</source>
        <translation>%1 je na %2, blíž než %3 ke své mezi %4</translation>
    </message>
    <message>
        <source>torque %1 N m over the limit %2 N m</source>
        <translation>moment %1 N m nad mezí %2 N m</translation>
    </message>
    <message>
        <source>force %1 N over the limit %2 N</source>
        <translation>síla %1 N nad mezí %2 N</translation>
    </message>
    <message>
        <source>FRI link quality %1 while %2; good or better is needed</source>
        <translation>kvalita spojení FRI %1 ve stavu %2; je potřeba alespoň dobrá</translation>
    </message>
    <message>
        <source>software stop (console)</source>
        <translation>softwarové zastavení (konzole)</translation>
    </message>
    <message>
        <source>smartPAD emergency stop</source>
        <translation>nouzové zastavení smartPADu</translation>
    </message>
    <message>
        <source>external emergency stop</source>
        <translation>externí nouzové zastavení</translation>
    </message>
    <message>
        <source>partner robot's emergency stop</source>
        <translation>nouzové zastavení partnerského robotu</translation>
    </message>
    <message>
        <source>robot safety stop</source>
        <translation>bezpečnostní zastavení robotu</translation>
    </message>
    <message>
        <source>drives off</source>
        <translation>pohony vypnuty</translation>
    </message>
    <message>
        <source>link silent</source>
        <translation>spojení mlčí</translation>
    </message>
    <message>
        <source>non-finite measurement</source>
        <translation>nekonečné nebo neplatné měření</translation>
    </message>
    <message>
        <source>non-finite command</source>
        <translation>nekonečný nebo neplatný příkaz</translation>
    </message>
    <message>
        <source>command step too large</source>
        <translation>příliš velký krok příkazu</translation>
    </message>
    <message>
        <source>joint limit margin</source>
        <translation>rezerva u limitu kloubu</translation>
    </message>
    <message>
        <source>force/torque limit</source>
        <translation>limit síly/momentu</translation>
    </message>
    <message>
        <source>connection quality too low</source>
        <translation>příliš nízká kvalita spojení</translation>
    </message>
    <message>
        <source>link lost</source>
        <translation>spojení ztraceno</translation>
    </message>
    <message>
        <source>unknown (%1)</source>
        <translation>neznámý (%1)</translation>
    </message>
    <message>
        <source>normal</source>
        <translation>normální</translation>
    </message>
    <message>
        <source>safety stop 0</source>
        <translation>bezpečnostní zastavení 0</translation>
    </message>
    <message>
        <source>safety stop 1</source>
        <translation>bezpečnostní zastavení 1</translation>
    </message>
    <message>
        <source>safety stop 2</source>
        <translation>bezpečnostní zastavení 2</translation>
    </message>
    <message>
        <source>T1 (reduced speed)</source>
        <translation>T1 (snížená rychlost)</translation>
    </message>
    <message>
        <source>T2</source>
        <translation>T2</translation>
    </message>
    <message>
        <source>automatic</source>
        <translation>automatický</translation>
    </message>
    <message>
        <source>off</source>
        <translation>vyp.</translation>
    </message>
    <message>
        <source>switching</source>
        <translation>přepíná</translation>
    </message>
    <message>
        <source>on</source>
        <translation>zap.</translation>
    </message>
    <message>
        <source>idle</source>
        <translation>nečinné</translation>
    </message>
    <message>
        <source>monitoring (wait)</source>
        <translation>sledování (čeká)</translation>
    </message>
    <message>
        <source>monitoring (ready)</source>
        <translation>sledování (připraveno)</translation>
    </message>
    <message>
        <source>commanding (wait)</source>
        <translation>řízení (čeká)</translation>
    </message>
    <message>
        <source>commanding (active)</source>
        <translation>řízení (aktivní)</translation>
    </message>
    <message>
        <source>poor</source>
        <translation>špatná</translation>
    </message>
    <message>
        <source>fair</source>
        <translation>slušná</translation>
    </message>
    <message>
        <source>good</source>
        <translation>dobrá</translation>
    </message>
    <message>
        <source>excellent</source>
        <translation>výborná</translation>
    </message>
    <message>
        <source>sole</source>
        <translation>podešev</translation>
    </message>
    <message>
        <source>toe</source>
        <translation>špička</translation>
    </message>
    <message>
        <source>vamp</source>
        <translation>nárt</translation>
    </message>
    <message>
        <source>quarters</source>
        <translation>boky</translation>
    </message>
    <message>
        <source>heel</source>
        <translation>pata</translation>
    </message>
    <message>
        <source>about %1 s</source>
        <translation>asi %1 s</translation>
    </message>
    <message>
        <source>about %1 min</source>
        <translation>asi %1 min</translation>
    </message>
    <message>
        <source>about %1 min %2 s</source>
        <translation>asi %1 min %2 s</translation>
    </message>
    <message>
        <source>The arm's first target is shown in blue in the 3D view. Keep clear of the arm.</source>
        <translation>První cíl ramene je modře ve 3D pohledu. Nevstupujte do dosahu ramene.</translation>
    </message>
    <message>
        <source>Resume finding the shoe from touch %1 of %2? The brush stays still until the strokes.</source>
        <translation>Pokračovat v hledání boty od dotyku %1 z %2? Kartáč stojí až do tahů.</translation>
    </message>
    <message>
        <source>Resume from stroke %1 of %2 (%3)? The brush runs again, pressing %4 N.</source>
        <translation>Pokračovat od tahu %1 z %2 (%3)? Kartáč se znovu rozběhne, přítlak %4 N.</translation>
    </message>
    <message>
        <source>Find the shoe by touching it at %1 points, then brush it where it is: %2 strokes, %3, pressing %4 N, the brush running.</source>
        <translation>Najít botu dotykem v %1 bodech a pak ji kartáčovat tam, kde je: %2 tahů, %3, přítlak %4 N, kartáč běží.</translation>
    </message>
    <message>
        <source>Brush the shoe: %1 strokes, %2, pressing %3 N, the brush running.</source>
        <translation>Kartáčovat botu: počet tahů %1, %2, přítlak %3 N, kartáč běží.</translation>
    </message>
    <message>
        <source>across x = %1 mm</source>
        <translation>napříč x = %1 mm</translation>
    </message>
    <message>
        <source>toe front y = %1 mm</source>
        <translation>špička zepředu y = %1 mm</translation>
    </message>
    <message>
        <source>heel back y = %1 mm</source>
        <translation>pata zezadu y = %1 mm</translation>
    </message>
    <message>
        <source>%1, first half</source>
        <translation>%1, první polovina</translation>
    </message>
    <message>
        <source>%1, second half</source>
        <translation>%1, druhá polovina</translation>
    </message>
    <message>
        <source>touch: heel back</source>
        <translation>dotyk: pata zezadu</translation>
    </message>
    <message>
        <source>touch: side +y, behind</source>
        <translation>dotyk: bok +y, vzadu</translation>
    </message>
    <message>
        <source>touch: side +y, in front</source>
        <translation>dotyk: bok +y, vpředu</translation>
    </message>
    <message>
        <source>touch: top</source>
        <translation>dotyk: shora</translation>
    </message>
    <message>
        <source>touch: toe front</source>
        <translation>dotyk: špička zepředu</translation>
    </message>
    <message>
        <source>touch: side -y</source>
        <translation>dotyk: bok -y</translation>
    </message>
    <message>
        <source>Jacobian check</source>
        <translation>Ověření jakobiánu</translation>
    </message>
    <message>
        <source>Torque model error</source>
        <translation>Chyba modelu momentů</translation>
    </message>
    <message>
        <source>Joint step response</source>
        <translation>Odezva kloubu na skok</translation>
    </message>
    <message>
        <source>Simulated force</source>
        <translation>Simulovaná síla</translation>
    </message>
    <message>
        <source>Real force</source>
        <translation>Skutečná síla</translation>
    </message>
    <message>
        <source>Brush noise</source>
        <translation>Šum kartáče</translation>
    </message>
    <message>
        <source>Thesis 9.1: deflections x_d in steps along each axis through J⁺; the error of the measured deflection against |x_d|.</source>
        <translation>Práce 9.1: výchylky x_d po krocích podél každé osy přes J⁺; chyba změřené výchylky vůči |x_d|.</translation>
    </message>
    <message>
        <source>Thesis 9.2: trajectory T1 without a tool; τ_ext of each joint at rest and in motion, and its spectral peaks.</source>
        <translation>Práce 9.2: trajektorie T1 bez nástroje; τ_ext každého kloubu v klidu a v pohybu a jeho spektrální špičky.</translation>
    </message>
    <message>
        <source>Thesis 9.3: a 0.017 rad step of one joint at P1 and P2; rise and settling time, overshoot, oscillation, model order.</source>
        <translation>Práce 9.3: skok 0,017 rad jednoho kloubu v P1 a P2; doba náběhu a ustálení, překmit, kmitání, řád modelu.</translation>
    </message>
    <message>
        <source>Thesis 9.4: ±F simulated along each axis at P3, K = 1000 and 500 (halved gains), both modes; 63 % time constants.</source>
        <translation>Práce 9.4: ±F simulovaná podél každé osy v P3, K = 1000 a 500 (poloviční zesílení), oba režimy; časové konstanty 63 %.</translation>
    </message>
    <message>
        <source>Thesis 9.5: pushes on the flange along each axis, both ways (scripted on the simulated cell); the deflection following the wrench.</source>
        <translation>Práce 9.5: tlaky na přírubu podél každé osy, oběma směry (na simulované buňce podle skriptu); výchylka sledující sílu a moment.</translation>
    </message>
    <message>
        <source>Thesis 9.6: the brush motor on and off at P5; noise frequency, mean and deviation per axis, offset shift; then contact with the shoe.</source>
        <translation>Práce 9.6: motor kartáče zapnutý a vypnutý v P5; frekvence šumu, průměr a odchylka v každé ose, posun nulové úrovně; pak kontakt s botou.</translation>
    </message>
    <message>
        <source>Axes</source>
        <translation>Osy</translation>
    </message>
    <message>
        <source>Deflections [m]</source>
        <translation>Výchylky [m]</translation>
    </message>
    <message>
        <source>Controller mode</source>
        <translation>Režim regulátoru</translation>
    </message>
    <message>
        <source>Stiffness K [N/m]</source>
        <translation>Tuhost K [N/m]</translation>
    </message>
    <message>
        <source>Each level [s]</source>
        <translation>Každá úroveň [s]</translation>
    </message>
    <message>
        <source>Averaged [s]</source>
        <translation>Průměrováno [s]</translation>
    </message>
    <message>
        <source>Poses</source>
        <translation>Polohy</translation>
    </message>
    <message>
        <source>Joint</source>
        <translation>Kloub</translation>
    </message>
    <message>
        <source>Step [rad]</source>
        <translation>Skok [rad]</translation>
    </message>
    <message>
        <source>Before the step [s]</source>
        <translation>Před skokem [s]</translation>
    </message>
    <message>
        <source>After the step [s]</source>
        <translation>Po skoku [s]</translation>
    </message>
    <message>
        <source>Highest model order</source>
        <translation>Nejvyšší řád modelu</translation>
    </message>
    <message>
        <source>Push [N]</source>
        <translation>Tlak [N]</translation>
    </message>
    <message>
        <source>Rise and fall [s]</source>
        <translation>Náběh a doběh [s]</translation>
    </message>
    <message>
        <source>Push held [s]</source>
        <translation>Držení tlaku [s]</translation>
    </message>
    <message>
        <source>Between pushes [s]</source>
        <translation>Mezi tlaky [s]</translation>
    </message>
    <message>
        <source>Cases</source>
        <translation>Případy</translation>
    </message>
    <message>
        <source>Force [N]</source>
        <translation>Síla [N]</translation>
    </message>
    <message>
        <source>Before the first step [s]</source>
        <translation>Před prvním skokem [s]</translation>
    </message>
    <message>
        <source>Rests [rad]</source>
        <translation>Zastávky [rad]</translation>
    </message>
    <message>
        <source>Speed (fraction of v_max)</source>
        <translation>Rychlost (podíl v_max)</translation>
    </message>
    <message>
        <source>Each rest [s]</source>
        <translation>Každá zastávka [s]</translation>
    </message>
    <message>
        <source>Settling left out [s]</source>
        <translation>Vynechané ustalování [s]</translation>
    </message>
    <message>
        <source>Spectral peaks</source>
        <translation>Spektrální špičky</translation>
    </message>
    <message>
        <source>Motor on at [s]</source>
        <translation>Zapnutí motoru v [s]</translation>
    </message>
    <message>
        <source>Motor off at [s]</source>
        <translation>Vypnutí motoru v [s]</translation>
    </message>
    <message>
        <source>Recorded after off [s]</source>
        <translation>Záznam po vypnutí [s]</translation>
    </message>
    <message>
        <source>Spin-up left out [s]</source>
        <translation>Vynechaný rozběh [s]</translation>
    </message>
    <message>
        <source>Contact pose [rad]</source>
        <translation>Poloha kontaktu [rad]</translation>
    </message>
    <message>
        <source>On the shoe [s]</source>
        <translation>Na botě [s]</translation>
    </message>
    <message>
        <source>K of the translations (K_p scaled by K/1000)</source>
        <translation>K pro posuny (K_p škálováno poměrem K/1000)</translation>
    </message>
    <message>
        <source>the axes, in turn</source>
        <translation>osy, postupně</translation>
    </message>
    <message>
        <source>the steps of x_d along each axis [m]</source>
        <translation>kroky x_d podél každé osy [m]</translation>
    </message>
    <message>
        <source>the controller mode</source>
        <translation>režim regulátoru</translation>
    </message>
    <message>
        <source>K of the translations</source>
        <translation>K pro posuny</translation>
    </message>
    <message>
        <source>each level [s]</source>
        <translation>každá úroveň [s]</translation>
    </message>
    <message>
        <source>the last part of each level, averaged [s]</source>
        <translation>poslední část každé úrovně, zprůměrovaná [s]</translation>
    </message>
    <message>
        <source>the poses, in turn</source>
        <translation>polohy, postupně</translation>
    </message>
    <message>
        <source>the stepped joint, 1–7</source>
        <translation>kloub, který skočí, 1–7</translation>
    </message>
    <message>
        <source>the step: at most one period's travel at v_max</source>
        <translation>skok: nejvýš dráha jedné periody při v_max</translation>
    </message>
    <message>
        <source>holding before the step [s]</source>
        <translation>držení před skokem [s]</translation>
    </message>
    <message>
        <source>recorded after the step [s]</source>
        <translation>záznam po skoku [s]</translation>
    </message>
    <message>
        <source>the highest model order tried</source>
        <translation>nejvyšší zkoušený řád modelu</translation>
    </message>
    <message>
        <source>the scripted push's force [N]</source>
        <translation>síla tlaku podle skriptu [N]</translation>
    </message>
    <message>
        <source>the push's rise and fall [s]</source>
        <translation>náběh a doběh tlaku [s]</translation>
    </message>
    <message>
        <source>the push held [s]</source>
        <translation>doba držení tlaku [s]</translation>
    </message>
    <message>
        <source>released, between pushes [s]</source>
        <translation>uvolněno, mezi tlaky [s]</translation>
    </message>
    <message>
        <source>mode-K: translational stiffness K [N/m]; the thesis mode's K_p scaled by K/1000</source>
        <translation>režim-K: translační tuhost K [N/m]; K_p režimu thesis škálováno poměrem K/1000</translation>
    </message>
    <message>
        <source>the simulated force [N]</source>
        <translation>simulovaná síla [N]</translation>
    </message>
    <message>
        <source>before the first step [s]</source>
        <translation>před prvním skokem [s]</translation>
    </message>
    <message>
        <source>T1's rests, 7 joints each, in order</source>
        <translation>zastávky trajektorie T1, po 7 kloubech, v pořadí</translation>
    </message>
    <message>
        <source>of v_max, every move</source>
        <translation>podíl v_max, při každém pohybu</translation>
    </message>
    <message>
        <source>each rest [s]</source>
        <translation>každá zastávka [s]</translation>
    </message>
    <message>
        <source>left out of the rest statistics after arriving [s]</source>
        <translation>po příjezdu vynecháno ze statistiky zastávky [s]</translation>
    </message>
    <message>
        <source>spectral peaks reported per joint</source>
        <translation>počet hlášených spektrálních špiček na kloub</translation>
    </message>
    <message>
        <source>motor on at [s]</source>
        <translation>zapnutí motoru v čase [s]</translation>
    </message>
    <message>
        <source>motor off at [s], after on_s + 1</source>
        <translation>vypnutí motoru v čase [s], nejdříve on_s + 1</translation>
    </message>
    <message>
        <source>recorded after switching off [s]</source>
        <translation>záznam po vypnutí [s]</translation>
    </message>
    <message>
        <source>left out after switching on [s]</source>
        <translation>vynecháno po zapnutí [s]</translation>
    </message>
    <message>
        <source>the brush on the shoe's vamp</source>
        <translation>kartáč na nártu boty</translation>
    </message>
    <message>
        <source>the brush running on the shoe [s]; 0 skips the contact</source>
        <translation>kartáč běží na botě [s]; 0 kontakt vynechá</translation>
    </message>
    <message>
        <source>KUKA FRI client (version to be detected)</source>
        <translation>klient KUKA FRI (verze se teprve zjistí)</translation>
    </message>
    <message>
        <source>KUKA FRI %1 client (detected from %2)</source>
        <translation>klient KUKA FRI %1 (zjištěno z %2)</translation>
    </message>
    <message>
        <source>KUKA FRI %1 client</source>
        <translation>klient KUKA FRI %1</translation>
    </message>
    <message>
        <source>%1 on port %2</source>
        <translation>%1 na portu %2</translation>
    </message>
    <message>
        <source>, controller %1 (no session yet)</source>
        <translation>, řídicí jednotka %1 (zatím bez relace)</translation>
    </message>
    <message>
        <source>, controller %1</source>
        <translation>, řídicí jednotka %1</translation>
    </message>
    <message>
        <source>a stop is latched (emergency stop or drives off): release and reset it first</source>
        <translation>zastavení je zablokováno (nouzové zastavení nebo vypnuté pohony): nejprve je uvolněte a resetujte</translation>
    </message>
    <message>
        <source>a stop is latched (%1): acknowledge it first</source>
        <translation>zastavení je zablokováno (%1): nejprve je potvrďte</translation>
    </message>
    <message>
        <source>no one to confirm it (a move must be confirmed before the robot moves)</source>
        <translation>není, kdo by to potvrdil (pohyb musí být potvrzen dřív, než se robot pohne)</translation>
    </message>
    <message>
        <source>not confirmed</source>
        <translation>nepotvrzeno</translation>
    </message>
    <message>
        <source>a stop was latched while the question was open: %1</source>
        <translation>během otevřeného dotazu se zablokovalo zastavení: %1</translation>
    </message>
    <message>
        <source>aborted by the operator</source>
        <translation>přerušeno obsluhou</translation>
    </message>
    <message>
        <source>the link ended: %1</source>
        <translation>spojení s robotem skončilo: %1</translation>
    </message>
    <message>
        <source>link ended: %1</source>
        <translation>spojení s robotem skončilo: %1</translation>
    </message>
    <message>
        <source>stopped: %1</source>
        <translation>zastaveno: %1</translation>
    </message>
    <message>
        <source>cannot record: %1</source>
        <translation>nelze nahrávat: %1</translation>
    </message>
    <message>
        <source>recording failed: %1</source>
        <translation>nahrávání selhalo: %1</translation>
    </message>
    <message>
        <source>settings: %1</source>
        <translation>nastavení regulátoru není platné: %1</translation>
    </message>
    <message>
        <source>settings refused: %1</source>
        <translation>regulátor nastavení odmítl: %1</translation>
    </message>
    <message>
        <source>move refused: %1</source>
        <translation>pohyb odmítnut: %1</translation>
    </message>
    <message>
        <source>motion refused: %1</source>
        <translation>pohyb odmítnut: %1</translation>
    </message>
    <message>
        <source>the plan has no strokes</source>
        <translation>plán nemá žádné tahy</translation>
    </message>
    <message>
        <source>the plan was made for another period</source>
        <translation>plán byl vytvořen pro jinou periodu řízení</translation>
    </message>
    <message>
        <source>cleaning settings: %1</source>
        <translation>nastavení čištění není platné: %1</translation>
    </message>
    <message>
        <source>controller: %1</source>
        <translation>regulátor pro čištění není platný: %1</translation>
    </message>
    <message>
        <source>not resumed: %1</source>
        <translation>nepokračovalo se: %1</translation>
    </message>
    <message>
        <source>the shoe was not found where its description has it: %1</source>
        <translation>bota nebyla nalezena tam, kde ji uvádí její popis: %1</translation>
    </message>
    <message>
        <source>ended</source>
        <translation>ukončeno</translation>
    </message>
    <message>
        <source>refused: a stop is latched (%1): acknowledge first</source>
        <translation>odmítnuto: zastavení je zablokováno (%1): nejprve je potvrďte</translation>
    </message>
    <message>
        <source>the move to pose %1: %2</source>
        <translation>přesun do polohy %1: %2</translation>
    </message>
    <message>
        <source>the arm did not come to rest at pose %1</source>
        <translation>rameno se v poloze %1 neustálilo</translation>
    </message>
    <message>
        <source>pose %1 was disturbed in %2 recordings in a row (its force changed by up to %3 N)</source>
        <translation>poloha %1 byla rušena v %2 záznamech po sobě (síla se změnila až o %3 N)</translation>
    </message>
    <message>
        <source>timed out</source>
        <translation>vypršel časový limit</translation>
    </message>
    <message>
        <source>moving to the start pose</source>
        <translation>přesun do výchozí polohy</translation>
    </message>
    <message>
        <source>running</source>
        <translation>probíhá</translation>
    </message>
    <message>
        <source>plots</source>
        <translation>kreslení grafů</translation>
    </message>
    <message>
        <source>motor off</source>
        <translation>motor kartáče vypnut</translation>
    </message>
    <message>
        <source>motor on</source>
        <translation>motor kartáče zapnut</translation>
    </message>
    <message>
        <source>onto the shoe</source>
        <translation>přesun na botu</translation>
    </message>
    <message>
        <source>brushing the shoe</source>
        <translation>kartáčování boty</translation>
    </message>
    <message>
        <source>axis %1</source>
        <translation>osa %1</translation>
    </message>
    <message>
        <source>to %1</source>
        <translation>přesun do %1</translation>
    </message>
    <message>
        <source>push the flange along %1</source>
        <translation>zatlačte na přírubu ve směru %1</translation>
    </message>
    <message>
        <source>case %1, axis %2</source>
        <translation>případ %1, osa %2</translation>
    </message>
    <message>
        <source>T1: move %1</source>
        <translation>trajektorie T1: přesun %1</translation>
    </message>
    <message>
        <source>the parameters file: %1</source>
        <translation>soubor parametrů: %1</translation>
    </message>
    <message>
        <source>expected key=value, got '%1'</source>
        <translation>očekáváno klíč=hodnota, zadáno „%1“</translation>
    </message>
    <message>
        <source>unknown parameter (expected one of: %1)</source>
        <translation>neznámý parametr (očekáván jeden z: %1)</translation>
    </message>
    <message>
        <source>expected one value, not a list</source>
        <translation>očekávána jedna hodnota, ne seznam</translation>
    </message>
    <message>
        <source>expected at least one value</source>
        <translation>očekávána alespoň jedna hodnota</translation>
    </message>
    <message>
        <source>expected a multiple of %1 values, got %2</source>
        <translation>očekáván násobek %1 hodnot, zadáno %2</translation>
    </message>
    <message>
        <source>expected a finite number, got '%1'</source>
        <translation>očekáváno konečné číslo, zadáno „%1“</translation>
    </message>
    <message>
        <source>must be within [%1, %2], got %3</source>
        <translation>musí být v rozsahu %1 až %2, zadáno %3</translation>
    </message>
    <message>
        <source>expected a non-empty text</source>
        <translation>očekáván neprázdný text</translation>
    </message>
    <message>
        <source>expected one of %1, got '%2'</source>
        <translation>očekáváno jedno z %1, zadáno „%2“</translation>
    </message>
    <message>
        <source>Run %1 (thesis %2), moving the robot to its start pose first; the robot moves under the procedure's control.</source>
        <translation>Spustí se %1 (práce %2): robot se nejprve přesune do výchozí polohy a pak se pohybuje podle procedury.</translation>
    </message>
    <message>
        <source>Run %1 (thesis %2); the robot moves under the procedure's control.</source>
        <translation>Spustí se %1 (práce %2): robot se pohybuje podle procedury.</translation>
    </message>
    <message>
        <source>Start the FRI application on the smartPAD with this PC as its client (IP and port), then check again.</source>
        <translation>Spusťte na smartPADu aplikaci FRI s tímto počítačem jako klientem (IP adresa a port) a pak kontrolu zopakujte.</translation>
    </message>
    <message>
        <source>Check the FRI configuration (setSendPeriodMilliSec) of the robot application.</source>
        <translation>Zkontrolujte konfiguraci FRI (setSendPeriodMilliSec) v aplikaci robota.</translation>
    </message>
    <message>
        <source>Set sendPeriod × receiveMultiplier in the robot application to a period the controller settings allow, or correct the settings.</source>
        <translation>Nastavte v aplikaci robota sendPeriod × receiveMultiplier na periodu, kterou nastavení regulátoru dovoluje, nebo nastavení opravte.</translation>
    </message>
    <message>
        <source>Look at the smartPAD's FRI messages; a session that ends by itself cannot be commanded.</source>
        <translation>Podívejte se na hlášení FRI na smartPADu; relaci, která sama končí, nelze řídit.</translation>
    </message>
    <message>
        <source>Check the network between this PC and the controller (a direct cable, no switch under load) and this PC's load.</source>
        <translation>Zkontrolujte síť mezi tímto počítačem a řídicí jednotkou (přímý kabel, žádný vytížený switch) a vytížení tohoto počítače.</translation>
    </message>
    <message>
        <source>Replies were missing: look at this PC's load and the network; run the check again.</source>
        <translation>Chyběly odpovědi: zkontrolujte vytížení tohoto počítače a síť a spusťte kontrolu znovu.</translation>
    </message>
    <message>
        <source>Run the check on an idle PC, with the real-time priority allowed (ulimit -r), on a direct cable.</source>
        <translation>Spusťte kontrolu na nevytíženém počítači s povolenou prioritou reálného času (ulimit -r) a na přímém kabelu.</translation>
    </message>
    <message>
        <source>Run the check while the robot application holds its position (positionHold).</source>
        <translation>Spusťte kontrolu, zatímco aplikace robota drží polohu (positionHold).</translation>
    </message>
    <message>
        <source>Release the stop and acknowledge it on the smartPAD before commanding.</source>
        <translation>Před řízením zastavení uvolněte a potvrďte je na smartPADu.</translation>
    </message>
    <message>
        <source>Check the robot application's FRI configuration.</source>
        <translation>Zkontrolujte konfiguraci FRI v aplikaci robota.</translation>
    </message>
    <message>
        <source>Keep the mode selector in one position while the cell runs.</source>
        <translation>Během provozu buňky nechte přepínač režimů v jedné poloze.</translation>
    </message>
    <message>
        <source>Switch to AUT for the cell's runs (T1 is fine for a first careful motion).</source>
        <translation>Pro provoz buňky přepněte do AUT (pro první opatrný pohyb stačí T1).</translation>
    </message>
    <message>
        <source>Switch the drives on (the robot application's motion enables them) and check again.</source>
        <translation>Zapněte pohony (zapne je pohyb aplikace robota) a kontrolu zopakujte.</translation>
    </message>
    <message>
        <source>Use positionHold with a PositionControlMode (or JointImpedanceControlMode) in the robot application.</source>
        <translation>V aplikaci robota použijte positionHold s PositionControlMode (nebo JointImpedanceControlMode).</translation>
    </message>
    <message>
        <source>Move the robot away from the limit on the smartPAD (or with the console's limit recovery).</source>
        <translation>Odjeďte robotem od meze pomocí smartPADu (nebo funkcí konzole pro návrat od meze).</translation>
    </message>
    <message>
        <source>Start from a pose farther from the limits (the cell's P3).</source>
        <translation>Začněte z polohy dál od mezí (poloha P3 buňky).</translation>
    </message>
    <message>
        <source>Add EStop.SmartPad, EStop.ExternalA/B and EStop.Partner to the FRI I/O configuration.</source>
        <translation>Přidejte EStop.SmartPad, EStop.ExternalA/B a EStop.Partner do konfigurace I/O pro FRI.</translation>
    </message>
    <message>
        <source>Release it (or fit the partner jumper plug) and acknowledge on the smartPAD.</source>
        <translation>Uvolněte je (nebo zasuňte propojku partnera) a potvrďte na smartPADu.</translation>
    </message>
    <message>
        <source>Add IOBox.Terminals to the FRI I/O configuration.</source>
        <translation>Přidejte IOBox.Terminals do konfigurace I/O pro FRI.</translation>
    </message>
    <message>
        <source>Check the I/O box's wiring against io/io-box.yaml of the resources (resources/ in the source tree, /usr/share/capek/ installed).</source>
        <translation>Zkontrolujte zapojení I/O boxu podle io/io-box.yaml mezi zdroji (resources/ ve zdrojovém stromu, /usr/share/capek/ po instalaci).</translation>
    </message>
    <message>
        <source>Switch the brush output off on the smartPAD.</source>
        <translation>Vypněte na smartPADu výstup kartáče.</translation>
    </message>
    <message>
        <source>Check the controller's time synchronisation (NTP) and its load; compare the smartPAD's FRI jitter.</source>
        <translation>Zkontrolujte synchronizaci času řídicí jednotky (NTP) a její vytížení; porovnejte s kolísáním FRI na smartPADu.</translation>
    </message>
    <message>
        <source>Check which tool is mounted, or run `capek calibrate --tool %1 --out FILE --robot HOST` and use the calibrated file.</source>
        <translation>Zkontrolujte, který nástroj je namontován, nebo spusťte `capek calibrate --tool %1 --out FILE --robot HOST` a použijte zkalibrovaný soubor.</translation>
    </message>
</context>
<context>
    <name>calibration</name>
    <message>
        <source>%1: cannot be read</source>
        <translation>%1: nelze přečíst</translation>
    </message>
    <message>
        <source>%1: format: expected "capek-calibration-baseline" (written by capek calibrate --mount none)</source>
        <translation>%1: format: očekáváno „capek-calibration-baseline“ (zapisuje ho capek calibrate --mount none)</translation>
    </message>
    <message>
        <source>%1: %2: expected a number</source>
        <translation>%1: %2: očekáváno číslo</translation>
    </message>
    <message>
        <source>%1: %2: expected %3 numbers</source>
        <translation>%1: %2: očekávaný počet čísel: %3</translation>
    </message>
    <message>
        <source>%1: %2: expected a list of joint vectors</source>
        <translation>%1: %2: očekáván seznam vektorů kloubů</translation>
    </message>
    <message>
        <source>recorded at %1 poses, this run plans %2 (--poses)</source>
        <translation>počet poloh referenčního měření: %1, tento běh jich plánuje: %2 (--poses)</translation>
    </message>
    <message>
        <source>recorded at other poses (pose %1 differs): run the baseline from the same start pose with the same --poses</source>
        <translation>zaznamenáno v jiných polohách (poloha %1 se liší): spusťte referenční měření ze stejné výchozí polohy se stejným --poses</translation>
    </message>
    <message>
        <source>at least 6 poses are needed, got %1</source>
        <translation>je potřeba alespoň 6 poloh, zadáno: %1</translation>
    </message>
    <message>
        <source>only %1 orientations are reachable at the calibration point</source>
        <translation>počet orientací dosažitelných v kalibračním bodě: jen %1</translation>
    </message>
    <message>
        <source>the reachable orientations make a badly conditioned set (condition number %1)</source>
        <translation>dosažitelné orientace tvoří špatně podmíněnou sadu (číslo podmíněnosti %1)</translation>
    </message>
    <message>
        <source>neither the brush off nor on: nothing to record</source>
        <translation>kartáč ani vypnutý, ani zapnutý: není co zaznamenat</translation>
    </message>
    <message>
        <source>the brush on without a tool: the motor is not mounted</source>
        <translation>kartáč zapnutý bez nástroje: motor není namontován</translation>
    </message>
    <message>
        <source>the brush on alone needs a baseline: without a motor-off run the motor's switch-on shift cannot be told from the arm's offset (record the brush off and on, or give a baseline)</source>
        <translation>jen se zapnutým kartáčem je potřeba referenční měření: bez běhu s vypnutým motorem nelze posun po zapnutí motoru odlišit od offsetu ramene (zaznamenejte kartáč vypnutý i zapnutý, nebo zadejte referenční měření)</translation>
    </message>
    <message>
        <source>a recorded pose holds a value that is not a number</source>
        <translation>zaznamenaná poloha obsahuje hodnotu, která není číslo</translation>
    </message>
    <message>
        <source>the poses are too alike to separate the unknowns (condition number %1, at most %2): spread the flange's orientations more</source>
        <translation>polohy jsou si příliš podobné, neznámé nelze oddělit (číslo podmíněnosti %1, nejvýše %2): rozložte orientace příruby více</translation>
    </message>
    <message>
        <source>the fitted mass is %1 kg: no tool, or the wrench is wrong</source>
        <translation>proložená hmotnost je %1 kg: chybí nástroj, nebo je chybný silový vektor</translation>
    </message>
    <message>
        <source>the tool's mass less the baseline's is %1 kg</source>
        <translation>hmotnost nástroje po odečtení referenčního měření je %1 kg</translation>
    </message>
</context>
<context>
    <name>capek::console::ArmView</name>
    <message>
        <source>3D view: no OpenGL on this display</source>
        <translation>3D pohled: na tomto displeji není OpenGL</translation>
    </message>
</context>
<context>
    <name>capek::console::BrushPanel</name>
    <message>
        <source>Brush motor</source>
        <translation>Motor kartáče</translation>
    </message>
    <message>
        <source>Start the brush motor? It runs until you switch it off (or a stop switches it off); the arm does not move. Keep clear of the brush.</source>
        <translation>Spustit motor kartáče? Poběží, dokud ho nevypnete (nebo ho nevypne zastavení); rameno se nepohne. Nepřibližujte se ke kartáči.</translation>
    </message>
    <message>
        <source>Refused: %1</source>
        <translation>Odmítnuto: %1</translation>
    </message>
    <message>
        <source>The brush motor's output on the robot; switching on asks first and is refused while stopped</source>
        <translation>Výstup motoru kartáče na robotu; před zapnutím se konzole zeptá a při zastavení zapnutí odmítne</translation>
    </message>
    <message>
        <source>What the console asks of the output</source>
        <translation>Co konzole na výstupu požaduje</translation>
    </message>
    <message>
        <source>What the robot reports on the output</source>
        <translation>Co robot na výstupu hlásí</translation>
    </message>
    <message>
        <source>From the strongest line of the force spectrum: the brush's unbalance shakes fx</source>
        <translation>Z nejsilnější čáry spektra síly: nevyváženost kartáče rozkmitává fx</translation>
    </message>
    <message>
        <source>The spread of the measured fx over the last 2 s</source>
        <translation>Rozptyl změřené fx za poslední 2 s</translation>
    </message>
    <message>
        <source>The loop's notch filter on the wrench, at the brush's frequency</source>
        <translation>Pásmová zádrž smyčky na síle a momentu, na frekvenci kartáče</translation>
    </message>
    <message>
        <source>The simulation's own rotor speed, to compare the estimate with</source>
        <translation>Skutečné otáčky rotoru v simulaci, pro srovnání s odhadem</translation>
    </message>
    <message>
        <source>Speed from the force spectrum: —</source>
        <translation>Otáčky ze spektra síly: —</translation>
    </message>
    <message>
        <source>Force noise: —</source>
        <translation>Šum síly: —</translation>
    </message>
    <message>
        <source>Speed from the force spectrum: %1 rpm (%2 Hz, %3 N)</source>
        <translation>Otáčky ze spektra síly: %1 ot/min (%2 Hz, %3 N)</translation>
    </message>
    <message>
        <source>Speed from the force spectrum: no brush line</source>
        <translation>Otáčky ze spektra síly: kartáč ve spektru není</translation>
    </message>
    <message>
        <source>Force noise (fx, σ over 2 s): %1 N</source>
        <translation>Šum síly (fx, σ za 2 s): %1 N</translation>
    </message>
    <message>
        <source>Switch brush OFF</source>
        <translation>Vypnout kartáč</translation>
    </message>
    <message>
        <source>Switch brush ON…</source>
        <translation>Zapnout kartáč…</translation>
    </message>
    <message>
        <source>Commanded output: %1</source>
        <translation>Povelový výstup: %1</translation>
    </message>
    <message>
        <source>on</source>
        <translation>zap.</translation>
    </message>
    <message>
        <source>off</source>
        <translation>vyp.</translation>
    </message>
    <message>
        <source>Reported by the robot: %1</source>
        <translation>Hlášeno robotem: %1</translation>
    </message>
    <message>
        <source>stated delay %1 ms</source>
        <translation>udávané zpoždění %1 ms</translation>
    </message>
    <message>
        <source>Notch filter: — (the console's loop is not running)</source>
        <translation>Pásmová zádrž: — (smyčka konzole neběží)</translation>
    </message>
    <message>
        <source>Notch filter: inactive (brush off or notch disabled); centre %1 Hz, %2</source>
        <translation>Pásmová zádrž: neaktivní (kartáč vypnut nebo zádrž zakázána); střed %1 Hz, %2</translation>
    </message>
    <message>
        <source>Notch filter: active at %1 Hz, tracking the brush at %2 Hz (%3 N); %4</source>
        <translation>Pásmová zádrž: aktivní na %1 Hz, sleduje kartáč na %2 Hz (%3 N); %4</translation>
    </message>
    <message>
        <source>Notch filter: active at %1 Hz, brush frequency not tracked yet; %2</source>
        <translation>Pásmová zádrž: aktivní na %1 Hz, frekvence kartáče zatím nesledována; %2</translation>
    </message>
    <message>
        <source>Simulated rotor speed (for comparison): %1 rpm</source>
        <translation>Simulované otáčky rotoru (pro srovnání): %1 ot/min</translation>
    </message>
</context>
<context>
    <name>capek::console::CalibrationWizard</name>
    <message>
        <source>Baseline file</source>
        <translation>Soubor referenčního měření</translation>
    </message>
    <message>
        <source>Calibration baselines (*.json)</source>
        <translation>Referenční měření kalibrace (*.json)</translation>
    </message>
    <message>
        <source>Tool calibration</source>
        <translation>Kalibrace nástroje</translation>
    </message>
    <message>
        <source>Start</source>
        <translation>Spustit</translation>
    </message>
    <message>
        <source>&lt; Back</source>
        <translation>&lt; Zpět</translation>
    </message>
    <message>
        <source>Next &gt;</source>
        <translation>Další &gt;</translation>
    </message>
    <message>
        <source>Finish</source>
        <translation>Dokončit</translation>
    </message>
    <message>
        <source>Cancel</source>
        <translation>Zrušit</translation>
    </message>
    <message>
        <source>Close</source>
        <translation>Zavřít</translation>
    </message>
    <message>
        <source>Calibrate the tool's weight</source>
        <translation>Kalibrace hmotnosti nástroje</translation>
    </message>
    <message>
        <source>Mass, centre of mass and wrench offset from the wrench at still poses</source>
        <translation>Hmotnost, těžiště a offset silového vektoru z měření v klidových polohách</translation>
    </message>
    <message>
        <source>Poses:</source>
        <translation>Polohy:</translation>
    </message>
    <message>
        <source>Brush motor:</source>
        <translation>Motor kartáče:</translation>
    </message>
    <message>
        <source>off (the weight only)</source>
        <translation>vypnutý (jen hmotnost)</translation>
    </message>
    <message>
        <source>on (needs a baseline)</source>
        <translation>zapnutý (vyžaduje referenční měření)</translation>
    </message>
    <message>
        <source>off, then on (the weight and the motor's shift)</source>
        <translation>vypnutý, pak zapnutý (hmotnost i posun od motoru)</translation>
    </message>
    <message>
        <source>Baseline (optional):</source>
        <translation>Referenční měření (volitelné):</translation>
    </message>
    <message>
        <source>a file from capek calibrate --mount none</source>
        <translation>soubor z capek calibrate --mount none</translation>
    </message>
    <message>
        <source>Browse…</source>
        <translation>Procházet…</translation>
    </message>
    <message>
        <source>Keep the current tool's flange part; the rest is the brush motor</source>
        <translation>Ponechat přírubu současného nástroje; zbytek je motor kartáče</translation>
    </message>
    <message>
        <source>Calibrating</source>
        <translation>Kalibrace probíhá</translation>
    </message>
    <message>
        <source>Every move is confirmed first; the estimate appears from the sixth pose</source>
        <translation>Každý pohyb se nejprve potvrzuje; odhad se objeví od šesté polohy</translation>
    </message>
    <message>
        <source>Abort (the robot holds)</source>
        <translation>Přerušit (robot zastaví)</translation>
    </message>
    <message>
        <source>Pose</source>
        <translation>Poloha</translation>
    </message>
    <message>
        <source>Brush</source>
        <translation>Kartáč</translation>
    </message>
    <message>
        <source>State</source>
        <translation>Stav</translation>
    </message>
    <message>
        <source>Attempts</source>
        <translation>Pokusy</translation>
    </message>
    <message>
        <source>Residual force [N]</source>
        <translation>Zbytková síla [N]</translation>
    </message>
    <message>
        <source>Residual moment [N·m]</source>
        <translation>Zbytkový moment [N·m]</translation>
    </message>
    <message>
        <source>Result</source>
        <translation>Výsledek</translation>
    </message>
    <message>
        <source>The calibrated tool beside the tool the controller uses now</source>
        <translation>Kalibrovaný nástroj vedle nástroje, který řízení používá nyní</translation>
    </message>
    <message>
        <source>Current: %1</source>
        <translation>Současný: %1</translation>
    </message>
    <message>
        <source>Calibrated</source>
        <translation>Kalibrovaný</translation>
    </message>
    <message>
        <source>Save tool file…</source>
        <translation>Uložit soubor nástroje…</translation>
    </message>
    <message>
        <source>Apply to the controller</source>
        <translation>Použít v řízení</translation>
    </message>
    <message>
        <source>&lt;p&gt;The arm moves the tool to &lt;b&gt;%1 orientations&lt;/b&gt; around one point above the shoe stand, waits until it is still and records the wrench at each pose for a second. From these the console finds the tool's mass, centre of mass and the wrench offset, and, with the brush motor running, the motor's switch-on shift. This takes about &lt;b&gt;%2 min&lt;/b&gt;.&lt;/p&gt;&lt;p&gt;&lt;b&gt;The arm moves.&lt;/b&gt; Before every move the target pose is shown in blue in the 3D view and you are asked to confirm. Mount the tool and keep it &lt;b&gt;free&lt;/b&gt;: nothing may touch the tool, the brush or the cable during the recordings (a disturbed recording is repeated).&lt;/p&gt;&lt;p&gt;Abort or Cancel at any step: the robot holds where it is under a latched stop (Acknowledge to continue).&lt;/p&gt;</source>
        <translation>&lt;p&gt;Rameno natočí nástroj do &lt;b&gt;%1 orientací&lt;/b&gt; kolem jednoho bodu nad stojanem boty, počká, až se ustálí, a v každé poloze sekundu zaznamenává silový vektor. Z toho konzole určí hmotnost nástroje, jeho těžiště a offset silového vektoru a při běžícím motoru kartáče i posun po jeho zapnutí. Trvá to asi &lt;b&gt;%2 min&lt;/b&gt;.&lt;/p&gt;&lt;p&gt;&lt;b&gt;Rameno se pohybuje.&lt;/b&gt; Před každým pohybem se cílová poloha zobrazí modře ve 3D pohledu a budete požádáni o potvrzení. Namontujte nástroj a nechte jej &lt;b&gt;volný&lt;/b&gt;: během záznamu se nástroje, kartáče ani kabelu nesmí nic dotýkat (narušený záznam se opakuje).&lt;/p&gt;&lt;p&gt;Přerušit nebo zrušit lze v kterémkoli kroku: robot zůstane stát na místě se zablokovaným zastavením (pokračujte potvrzením).&lt;/p&gt;</translation>
    </message>
    <message>
        <source>A stop is latched: acknowledge it first</source>
        <translation>Zastavení je zablokováno: nejprve je potvrďte</translation>
    </message>
    <message>
        <source>An experiment is running</source>
        <translation>Probíhá experiment</translation>
    </message>
    <message>
        <source>Baseline: %1</source>
        <translation>Referenční měření: %1</translation>
    </message>
    <message>
        <source>No calibration poses from here: %1</source>
        <translation>Odsud nejsou kalibrační polohy: %1</translation>
    </message>
    <message>
        <source>Baseline: %1 poses, apparent mass %2 kg (the arm's model error), subtracted</source>
        <translation>Referenční měření: %1 poloh, zdánlivá hmotnost %2 kg (chyba modelu ramene), odečte se</translation>
    </message>
    <message>
        <source>No baseline: the arm's model error (about 1 % of the mass) stays in the result</source>
        <translation>Bez referenčního měření: chyba modelu ramene (asi 1 % hmotnosti) zůstane ve výsledku</translation>
    </message>
    <message>
        <source>on</source>
        <translation>zap.</translation>
    </message>
    <message>
        <source>off</source>
        <translation>vyp.</translation>
    </message>
    <message>
        <source>Estimate: from the sixth recorded pose</source>
        <translation>Odhad: od šesté zaznamenané polohy</translation>
    </message>
    <message>
        <source>Not started: %1</source>
        <translation>Nespuštěno: %1</translation>
    </message>
    <message>
        <source>Waiting for the first confirmation</source>
        <translation>Čeká se na první potvrzení</translation>
    </message>
    <message>
        <source>awaiting confirmation</source>
        <translation>čeká na potvrzení</translation>
    </message>
    <message>
        <source>Pose %1 of %2 (brush %3): confirm the move (the target is shown in blue in the 3D view)</source>
        <translation>Poloha %1 z %2 (kartáč %3): potvrďte pohyb (cíl je modře ve 3D pohledu)</translation>
    </message>
    <message>
        <source>Move the arm to calibration pose %1 of %2 (brush %3)? The target is shown in blue in the 3D view; the arm moves with compliance off. Keep clear of it.</source>
        <translation>Přesunout rameno do kalibrační polohy %1 z %2 (kartáč %3)? Cíl je modře ve 3D pohledu; rameno se pohybuje s vypnutou poddajností. Nezdržujte se v jeho dosahu.</translation>
    </message>
    <message>
        <source>Calibration: move the arm?</source>
        <translation>Kalibrace: pohnout ramenem?</translation>
    </message>
    <message>
        <source>not confirmed</source>
        <translation>nepotvrzeno</translation>
    </message>
    <message>
        <source>moving</source>
        <translation>pohyb</translation>
    </message>
    <message>
        <source>settling</source>
        <translation>ustalování</translation>
    </message>
    <message>
        <source>recording</source>
        <translation>záznam</translation>
    </message>
    <message>
        <source>disturbed: repeating</source>
        <translation>narušeno: opakuje se</translation>
    </message>
    <message>
        <source>brush spinning up</source>
        <translation>kartáč se roztáčí</translation>
    </message>
    <message>
        <source>Pose %1 of %2 (brush %3): %4</source>
        <translation>Poloha %1 z %2 (kartáč %3): %4</translation>
    </message>
    <message>
        <source>recorded</source>
        <translation>zaznamenáno</translation>
    </message>
    <message>
        <source>Estimate (brush %1, %2 poses): mass %3 kg, centre of mass %4 mm, offset f %5 N, m %6 N·m; condition number %7</source>
        <translation>Odhad (kartáč %1, %2 poloh): hmotnost %3 kg, těžiště %4 mm, offset f %5 N, m %6 N·m; číslo podmíněnosti %7</translation>
    </message>
    <message>
        <source>Estimate: from the sixth recorded pose (%1 recorded)</source>
        <translation>Odhad: od šesté zaznamenané polohy (zaznamenáno %1)</translation>
    </message>
    <message>
        <source>Completed: %1 recordings, %2 repeated after a disturbance. Next: the result.</source>
        <translation>Dokončeno: %1 záznamů, %2 opakováno po narušení. Dále: výsledek.</translation>
    </message>
    <message>
        <source>Not completed: %1. The robot holds where it is; acknowledge the stop to continue.</source>
        <translation>Nedokončeno: %1. Robot stojí na místě; pro pokračování potvrďte zastavení.</translation>
    </message>
    <message>
        <source>%1 poses, condition number %2 (refused above %3), largest residual %4 N, %5 recordings repeated; baseline %6.</source>
        <translation>%1 poloh, číslo podmíněnosti %2 (odmítá se nad %3), největší zbytek %4 N, opakováno %5 záznamů; referenční měření %6.</translation>
    </message>
    <message>
        <source>subtracted</source>
        <translation>odečteno</translation>
    </message>
    <message>
        <source>none (the arm's model error is in the result)</source>
        <translation>žádné (chyba modelu ramene je ve výsledku)</translation>
    </message>
    <message>
        <source>total mass [kg]</source>
        <translation>celková hmotnost [kg]</translation>
    </message>
    <message>
        <source>kg</source>
        <translation>kg</translation>
    </message>
    <message>
        <source>centre of mass [mm]</source>
        <translation>těžiště [mm]</translation>
    </message>
    <message>
        <source>mm</source>
        <translation>mm</translation>
    </message>
    <message>
        <source>%1: mass [kg]</source>
        <translation>%1: hmotnost [kg]</translation>
    </message>
    <message>
        <source>%1: centre of mass [mm]</source>
        <translation>%1: těžiště [mm]</translation>
    </message>
    <message>
        <source>wrench offset, force [N]</source>
        <translation>offset, síla [N]</translation>
    </message>
    <message>
        <source>N</source>
        <translation>N</translation>
    </message>
    <message>
        <source>wrench offset, moment [N·m]</source>
        <translation>offset, moment [N·m]</translation>
    </message>
    <message>
        <source>N·m</source>
        <translation>N·m</translation>
    </message>
    <message>
        <source>brush-on offset, force [N]</source>
        <translation>offset při zapnutém kartáči, síla [N]</translation>
    </message>
    <message>
        <source>not measured (kept)</source>
        <translation>neměřeno (ponecháno)</translation>
    </message>
    <message>
        <source>Changed by %1 (it matters from %2 %3): check the tool before applying it</source>
        <translation>Změna o %1 (podstatná od %2 %3): před použitím nástroj zkontrolujte</translation>
    </message>
    <message>
        <source>%1 by %2</source>
        <translation>%1 o %2</translation>
    </message>
    <message>
        <source>No difference that matters against the current tool file (mass within %1 kg, centre of mass within %2 mm, offsets within %3 N and %4 N·m).</source>
        <translation>Proti současnému souboru nástroje žádný podstatný rozdíl (hmotnost do %1 kg, těžiště do %2 mm, offsety do %3 N a %4 N·m).</translation>
    </message>
    <message>
        <source>Differences that matter (highlighted): %1. Check the tool's mounting before applying it.</source>
        <translation>Podstatné rozdíly (zvýrazněné): %1. Před použitím zkontrolujte upevnění nástroje.</translation>
    </message>
    <message>
        <source>no calibrated tool</source>
        <translation>žádný kalibrovaný nástroj</translation>
    </message>
    <message>
        <source>%1: cannot be written</source>
        <translation>%1: nelze zapsat</translation>
    </message>
    <message>
        <source>%1 saved, but the report %2 cannot be written</source>
        <translation>%1 uložen, ale zprávu %2 nelze zapsat</translation>
    </message>
    <message>
        <source>Saved the tool file to %1 and the report to %2</source>
        <translation>Soubor nástroje uložen do %1 a zpráva do %2</translation>
    </message>
    <message>
        <source>Save the tool file</source>
        <translation>Uložit soubor nástroje</translation>
    </message>
    <message>
        <source>Tool files (*.yaml)</source>
        <translation>Soubory nástrojů (*.yaml)</translation>
    </message>
    <message>
        <source>Applied: the controller compensates the calibrated tool (%1 kg) from its next cycle</source>
        <translation>Použito: řízení kompenzuje kalibrovaný nástroj (%1 kg) od příštího cyklu</translation>
    </message>
    <message>
        <source>Apply the calibrated tool?</source>
        <translation>Použít kalibrovaný nástroj?</translation>
    </message>
    <message>
        <source>Apply the calibrated tool (%1 kg) to the controller? The compensated force changes at once; with compliance on the arm may move by the difference.</source>
        <translation>Použít kalibrovaný nástroj (%1 kg) v řízení? Kompenzovaná síla se změní okamžitě; se zapnutou poddajností se rameno může o rozdíl pohnout.</translation>
    </message>
    <message>
        <source>Not applied: %1</source>
        <translation>Nepoužito: %1</translation>
    </message>
    <message>
        <source>Calibration completed</source>
        <translation>Kalibrace dokončena</translation>
    </message>
    <message>
        <source>Calibration not completed</source>
        <translation>Kalibrace nedokončena</translation>
    </message>
    <message>
        <source>Not completed: %1. The robot holds where it is.</source>
        <translation>Nedokončeno: %1. Robot stojí na místě.</translation>
    </message>
</context>
<context>
    <name>capek::console::CheckDialog</name>
    <message>
        <source>Folder for the check reports</source>
        <translation>Složka pro zprávy z kontrol</translation>
    </message>
    <message>
        <source>Choose a folder for the report.</source>
        <translation>Vyberte složku pro zprávu.</translation>
    </message>
    <message>
        <source>Not started: %1</source>
        <translation>Nespuštěno: %1</translation>
    </message>
    <message>
        <source>Checking… the robot is answered with its own position; nothing moves.</source>
        <translation>Kontroluje se… robotu se odpovídá jeho vlastní polohou; nic se nepohne.</translation>
    </message>
    <message>
        <source>Check connection</source>
        <translation>Kontrola spojení</translation>
    </message>
    <message>
        <source>A monitor-only session before anything moves: the console answers the robot with its own position and never commands motion, then judges the period, the connection's quality and latency, the robot's state and modes, the joints' margins, the payload against the tool file, the e-stops and I/O, and the controller's clock.</source>
        <translation>Relace jen pro sledování, než se cokoli pohne: konzole odpovídá robotu jeho vlastní polohou a nikdy nepřikazuje pohyb; pak posoudí periodu, kvalitu a zpoždění spojení, stav a režimy robota, rezervy kloubů, zátěž proti souboru nástroje, nouzová zastavení a I/O a hodiny řídicí jednotky.</translation>
    </message>
    <message>
        <source>Duration</source>
        <translation>Doba trvání</translation>
    </message>
    <message>
        <source>Report folder</source>
        <translation>Složka pro zprávu</translation>
    </message>
    <message>
        <source>Choose…</source>
        <translation>Vybrat…</translation>
    </message>
    <message>
        <source>Start check</source>
        <translation>Spustit kontrolu</translation>
    </message>
    <message>
        <source>Close</source>
        <translation>Zavřít</translation>
    </message>
    <message>
        <source>Finding</source>
        <translation>Zjištění</translation>
    </message>
    <message>
        <source>Verdict</source>
        <translation>Výsledek</translation>
    </message>
    <message>
        <source>Figure</source>
        <translation>Hodnota</translation>
    </message>
    <message>
        <source>The check runs over FRI only: start the console with --robot HOST[:PORT].</source>
        <translation>Kontrola běží jen přes FRI: spusťte konzoli s --robot HOST[:PORT].</translation>
    </message>
    <message>
        <source>Waiting for the robot's FRI session…</source>
        <translation>Čeká se na relaci FRI robota…</translation>
    </message>
    <message>
        <source>Connection</source>
        <translation>Spojení</translation>
    </message>
    <message>
        <source>Period and receive multiplier</source>
        <translation>Perioda a násobitel příjmu</translation>
    </message>
    <message>
        <source>Connection quality</source>
        <translation>Kvalita spojení</translation>
    </message>
    <message>
        <source>Reply latency and missed periods</source>
        <translation>Zpoždění odpovědí a vynechané periody</translation>
    </message>
    <message>
        <source>Session and motion</source>
        <translation>Relace a pohyb</translation>
    </message>
    <message>
        <source>Safety state</source>
        <translation>Stav bezpečnosti</translation>
    </message>
    <message>
        <source>Operation mode</source>
        <translation>Provozní režim</translation>
    </message>
    <message>
        <source>Drives</source>
        <translation>Pohony</translation>
    </message>
    <message>
        <source>Control mode</source>
        <translation>Režim řízení</translation>
    </message>
    <message>
        <source>Joints and limit margins</source>
        <translation>Klouby a rezervy k mezím</translation>
    </message>
    <message>
        <source>Payload (τ_ext at rest against the tool file)</source>
        <translation>Zátěž (τ_ext v klidu proti souboru nástroje)</translation>
    </message>
    <message>
        <source>E-stop circuits</source>
        <translation>Obvody nouzového zastavení</translation>
    </message>
    <message>
        <source>I/O box signals</source>
        <translation>Signály I/O boxu</translation>
    </message>
    <message>
        <source>Clock and timestamp regularity</source>
        <translation>Hodiny a pravidelnost časových značek</translation>
    </message>
    <message>
        <source>pass</source>
        <translation>vyhovuje</translation>
    </message>
    <message>
        <source>warn</source>
        <translation>varování</translation>
    </message>
    <message>
        <source>fail</source>
        <translation>nevyhovuje</translation>
    </message>
    <message>
        <source>PASS</source>
        <translation>VYHOVUJE</translation>
    </message>
    <message>
        <source>WARN</source>
        <translation>VAROVÁNÍ</translation>
    </message>
    <message>
        <source>FAIL</source>
        <translation>NEVYHOVUJE</translation>
    </message>
    <message>
        <source>Result: %1. Report: %2</source>
        <translation>Výsledek: %1. Zpráva: %2</translation>
    </message>
    <message>
        <source>Result: %1. The report could not be written: %2</source>
        <translation>Výsledek: %1. Zprávu nelze zapsat: %2</translation>
    </message>
</context>
<context>
    <name>capek::console::CleanPanel</name>
    <message>
        <source>N, last %1 s</source>
        <translation>N, posledních %1 s</translation>
    </message>
    <message>
        <source>Open a shoe file</source>
        <translation>Otevřít soubor boty</translation>
    </message>
    <message>
        <source>Shoe files (*.yaml *.yml);;All files (*)</source>
        <translation>Soubory bot (*.yaml *.yml);;Všechny soubory (*)</translation>
    </message>
    <message>
        <source>Cannot use %1:
%2</source>
        <translation>%1 nelze použít:
%2</translation>
    </message>
    <message>
        <source>%1 strokes, %2 (estimated), on %3</source>
        <translation>Počet tahů %1, %2 (odhad), bota: %3</translation>
    </message>
    <message>
        <source>Planned where the touches found the shoe.</source>
        <translation>Naplánováno tam, kde dotyky botu našly.</translation>
    </message>
    <message>
        <source>First %1 touches find where the shoe really is; the strokes are then planned there.</source>
        <translation>Nejprve %1 dotyků zjistí, kde bota skutečně je; tahy se pak naplánují tam.</translation>
    </message>
    <message>
        <source>The shoe is set down where it is shown in blue when the run starts.</source>
        <translation>Po spuštění se bota postaví tam, kde je zobrazena modře.</translation>
    </message>
    <message>
        <source>%1. %2 (%3, %4 s)</source>
        <translation>%1. %2 (%3, %4 s)</translation>
    </message>
    <message>
        <source>Running…</source>
        <translation>Běží…</translation>
    </message>
    <message>
        <source>Resume the cleaning?</source>
        <translation>Pokračovat v čištění?</translation>
    </message>
    <message>
        <source>Clean the shoe?</source>
        <translation>Vyčistit botu?</translation>
    </message>
    <message>
        <source>First target: %1</source>
        <translation>První cíl: %1</translation>
    </message>
    <message>
        <source>Refused: %1</source>
        <translation>Odmítnuto: %1</translation>
    </message>
    <message>
        <source>Completed: %1 of %2 strokes brushed.</source>
        <translation>Dokončeno: vykartáčováno %1 z %2 tahů.</translation>
    </message>
    <message>
        <source>Aborted in stroke %1 of %2: %3</source>
        <translation>Přerušeno v tahu %1 z %2: %3</translation>
    </message>
    <message>
        <source>Not completed (stroke %1 of %2): %3</source>
        <translation>Nedokončeno (tah %1 z %2): %3</translation>
    </message>
    <message>
        <source>Resumed after a stop: %1×</source>
        <translation>Pokračování po zastavení: %1×</translation>
    </message>
    <message>
        <source>Shoe found %1, %2, %3 mm and %4° from where expected (fit %5 mm RMS); the strokes planned there.</source>
        <translation>Bota nalezena %1, %2, %3 mm a %4° od očekávané polohy (shoda %5 mm RMS); tahy naplánovány tam.</translation>
    </message>
    <message>
        <source>Normal-force RMS error: %1 N (target ≤ 1 N)</source>
        <translation>RMS chyba normálové síly: %1 N (cíl ≤ 1 N)</translation>
    </message>
    <message>
        <source>Largest contact force: %1 N</source>
        <translation>Největší kontaktní síla: %1 N</translation>
    </message>
    <message>
        <source>Upper brushed: %1 % (target ≥ 95 %)</source>
        <translation>Vykartáčovaný svršek: %1 % (cíl ≥ 95 %)</translation>
    </message>
    <message>
        <source>Duration: %1 s (estimated %2 s)</source>
        <translation>Doba: %1 s (odhad %2 s)</translation>
    </message>
    <message>
        <source>Forces from the physics (the simulated contact force).</source>
        <translation>Síly z fyziky (simulovaná kontaktní síla).</translation>
    </message>
    <message>
        <source>Forces from the controller's estimate (its wrench along the planned normal).</source>
        <translation>Síly z odhadu regulátoru (jeho síla podél plánované normály).</translation>
    </message>
    <message>
        <source>Files in %1: %2</source>
        <translation>Soubory v %1: %2</translation>
    </message>
    <message>
        <source>Figures: %1</source>
        <translation>Obrázky: %1</translation>
    </message>
    <message>
        <source>Shoe</source>
        <translation>Bota</translation>
    </message>
    <message>
        <source>%1 (%2)</source>
        <translation>%1 (%2)</translation>
    </message>
    <message>
        <source>Built-in</source>
        <translation>Vestavěná</translation>
    </message>
    <message>
        <source>Open…</source>
        <translation>Otevřít…</translation>
    </message>
    <message>
        <source>Brushing</source>
        <translation>Kartáčování</translation>
    </message>
    <message>
        <source>Force [N]</source>
        <translation>Síla [N]</translation>
    </message>
    <message>
        <source>Limit [N]</source>
        <translation>Mez [N]</translation>
    </message>
    <message>
        <source>Speed [mm/s]</source>
        <translation>Rychlost [mm/s]</translation>
    </message>
    <message>
        <source>Spacing [mm]</source>
        <translation>Rozteč [mm]</translation>
    </message>
    <message>
        <source>The normal force the brush presses with, 1–30 N</source>
        <translation>Normálová síla, kterou kartáč tlačí, 1–30 N</translation>
    </message>
    <message>
        <source>Above this force the arm stops (latched)</source>
        <translation>Nad touto silou se rameno zastaví (s blokováním)</translation>
    </message>
    <message>
        <source>The roller's speed along a stroke</source>
        <translation>Rychlost válce podél tahu</translation>
    </message>
    <message>
        <source>The distance between neighbouring strokes</source>
        <translation>Vzdálenost sousedních tahů</translation>
    </message>
    <message>
        <source>Shoe shift (simulated cell)</source>
        <translation>Posun boty (simulovaná buňka)</translation>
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
        <translation>natočení [°]</translation>
    </message>
    <message>
        <source>Only with the embedded simulated cell: on the robot the shoe is where it stands.</source>
        <translation>Jen u vestavěné simulované buňky: u robotu stojí bota tam, kde stojí.</translation>
    </message>
    <message>
        <source>Clean the shoe</source>
        <translation>Vyčistit botu</translation>
    </message>
    <message>
        <source>Output folder</source>
        <translation>Výstupní složka</translation>
    </message>
    <message>
        <source>Preview</source>
        <translation>Náhled</translation>
    </message>
    <message>
        <source>Plan the strokes and show them in the 3D view; nothing moves</source>
        <translation>Naplánuje tahy a ukáže je ve 3D pohledu; nic se nepohne</translation>
    </message>
    <message>
        <source>The built-in test shoe</source>
        <translation>Vestavěná zkušební bota</translation>
    </message>
    <message>
        <source>A shoe description (YAML) or a scanned mesh</source>
        <translation>Popis boty (YAML) nebo naskenovaná síť</translation>
    </message>
    <message>
        <source>Each cleaning writes a new subfolder here</source>
        <translation>Každé čištění sem zapíše novou podsložku</translation>
    </message>
    <message>
        <source>Ends the cleaning; the arm holds where it is</source>
        <translation>Ukončí čištění; rameno zůstane stát, kde je</translation>
    </message>
    <message>
        <source>Moves the simulated shoe away from where the plan expects it</source>
        <translation>Posune simulovanou botu z místa, kde ji plán čeká</translation>
    </message>
    <message>
        <source>Run…</source>
        <translation>Spustit…</translation>
    </message>
    <message>
        <source>Abort</source>
        <translation>Přerušit</translation>
    </message>
    <message>
        <source>Overall</source>
        <translation>Celkem</translation>
    </message>
    <message>
        <source>The plan cannot be made: %1</source>
        <translation>Plán nelze sestavit: %1</translation>
    </message>
    <message>
        <source>Preview plans the strokes (nothing moves).</source>
        <translation>Náhled naplánuje tahy (nic se nepohne).</translation>
    </message>
    <message>
        <source>Acknowledge the stop first</source>
        <translation>Nejprve potvrďte zastavení</translation>
    </message>
    <message>
        <source>Brushes the shoe (asks first)</source>
        <translation>Vykartáčuje botu (nejdřív se zeptá)</translation>
    </message>
    <message>
        <source>Finding the shoe: touch %1 of %2 (the brush still)</source>
        <translation>Hledání boty: dotyk %1 z %2 (kartáč stojí)</translation>
    </message>
    <message>
        <source>Waiting for confirmation</source>
        <translation>Čeká na potvrzení</translation>
    </message>
    <message>
        <source>Stroke %1 of %2: %3</source>
        <translation>Tah %1 z %2: %3</translation>
    </message>
    <message>
        <source>Stopped: acknowledge to be asked whether to resume from it</source>
        <translation>Zastaveno: po potvrzení zastavení přijde dotaz, zda od něj pokračovat</translation>
    </message>
    <message>
        <source>Where the shoe really stands against where the plan expects it: the plan does not know the shift; the touches find the shoe and the force its surface.</source>
        <translation>Kde bota skutečně stojí oproti tomu, kde ji čeká plán: plán posun nezná; botu najdou dotyky a její povrch síla.</translation>
    </message>
    <message>
        <source>%1 %</source>
        <translation>%1 %</translation>
    </message>
    <message>
        <source>Normal force: %1 N (reference %2 N; %3)</source>
        <translation>Normálová síla: %1 N (požadovaná %2 N; %3)</translation>
    </message>
    <message>
        <source>the simulated contact force</source>
        <translation>simulovaná kontaktní síla</translation>
    </message>
    <message>
        <source>the controller's estimate</source>
        <translation>odhad regulátoru</translation>
    </message>
    <message>
        <source>Coverage: %1 % of the upper (%2 of %3 cells brushed; green in the 3D view)</source>
        <translation>Pokrytí: %1 % svršku (vykartáčováno %2 z %3 buněk; zeleně ve 3D pohledu)</translation>
    </message>
    <message>
        <source>Planning the strokes…</source>
        <translation>Plánují se tahy…</translation>
    </message>
    <message>
        <source>Aborted before it started: %1</source>
        <translation>Přerušeno před začátkem: %1</translation>
    </message>
    <message>
        <source>the built-in shoe</source>
        <translation>vestavěná</translation>
    </message>
    <message>
        <source>built-in</source>
        <translation>vestavěná</translation>
    </message>
</context>
<context>
    <name>capek::console::Confirmation</name>
    <message>
        <source>&amp;Yes</source>
        <translation>&amp;Ano</translation>
    </message>
    <message>
        <source>&amp;No</source>
        <translation>&amp;Ne</translation>
    </message>
</context>
<context>
    <name>capek::console::ControllerFacade</name>
    <message>
        <source>unknown pose '%1'</source>
        <translation>neznámá poloha '%1'</translation>
    </message>
    <message>
        <source>no built-in tool for the cell's mount</source>
        <translation>pro nástroj buňky není vestavěný popis</translation>
    </message>
    <message>
        <source>period_s: must be the link's period, %1 s</source>
        <translation>period_s: musí být perioda spojení, %1 s</translation>
    </message>
    <message>
        <source>an experiment, a calibration or a cleaning is running: apply the settings after it</source>
        <translation>probíhá experiment, kalibrace nebo čištění: nastavení použijte až po něm</translation>
    </message>
    <message>
        <source>no session with the robot: waiting for it</source>
        <translation>žádná relace s robotem: čeká se na ni</translation>
    </message>
    <message>
        <source>the robot's session is refused: %1</source>
        <translation>relace robotu je odmítnuta: %1</translation>
    </message>
    <message>
        <source>the robot is stopped: acknowledge the stop first</source>
        <translation>robot stojí: nejprve potvrďte zastavení</translation>
    </message>
    <message>
        <source>an experiment is running</source>
        <translation>běží experiment</translation>
    </message>
    <message>
        <source>a calibration is running</source>
        <translation>probíhá kalibrace</translation>
    </message>
    <message>
        <source>a cleaning is running</source>
        <translation>probíhá čištění</translation>
    </message>
    <message>
        <source>the connection check is running</source>
        <translation>probíhá kontrola spojení</translation>
    </message>
    <message>
        <source>the target is outside the joint limits</source>
        <translation>cíl je mimo limity kloubů</translation>
    </message>
    <message>
        <source>the connection check runs over FRI only (start the console with --robot)</source>
        <translation>kontrola spojení běží jen přes FRI (spusťte konzoli s --robot)</translation>
    </message>
    <message>
        <source>an experiment, a calibration, a cleaning or a check is running</source>
        <translation>probíhá experiment, kalibrace, čištění nebo kontrola</translation>
    </message>
    <message>
        <source>the robot is moving: start the check once it holds</source>
        <translation>robot se pohybuje: kontrolu spusťte, až bude stát</translation>
    </message>
    <message>
        <source>the duration must be 0.5–3600 s</source>
        <translation>doba trvání musí být 0,5–3600 s</translation>
    </message>
    <message>
        <source>no folder for the report</source>
        <translation>chybí složka pro zprávu</translation>
    </message>
    <message>
        <source>cannot make the folder %1</source>
        <translation>složku %1 nelze vytvořit</translation>
    </message>
    <message>
        <source>an experiment, a calibration or a cleaning is already running</source>
        <translation>již probíhá experiment, kalibrace nebo čištění</translation>
    </message>
    <message>
        <source>unknown experiment '%1'</source>
        <translation>neznámý experiment '%1'</translation>
    </message>
    <message>
        <source>an experiment, a calibration or a cleaning is running</source>
        <translation>probíhá experiment, kalibrace nebo čištění</translation>
    </message>
    <message>
        <source>Refused: %1</source>
        <translation>Odmítnuto: %1</translation>
    </message>
    <message>
        <source>Completed.</source>
        <translation>Dokončeno.</translation>
    </message>
    <message>
        <source>Aborted: %1</source>
        <translation>Přerušeno: %1</translation>
    </message>
    <message>
        <source>%1 samples, %2 drops</source>
        <translation>%1 vzorků, %2 ztracených</translation>
    </message>
    <message>
        <source>the shoe's shift is the simulated cell's: on the robot the shoe is where it stands</source>
        <translation>posun boty patří simulované buňce: u robotu stojí bota tam, kde stojí</translation>
    </message>
    <message>
        <source>%1 is a scanned mesh: the simulated cell builds shoes from primitives only; brush it on the robot</source>
        <translation>%1 je naskenovaná síť: simulovaná buňka staví boty jen z primitiv; kartáčujte ji na robotu</translation>
    </message>
    <message>
        <source>a plan is being made: wait for it</source>
        <translation>plán se právě připravuje: počkejte na něj</translation>
    </message>
</context>
<context>
    <name>capek::console::ExperimentForm</name>
    <message>
        <source>unknown experiment</source>
        <translation>neznámý experiment</translation>
    </message>
</context>
<context>
    <name>capek::console::ExperimentsPanel</name>
    <message>
        <source>unknown pose %1</source>
        <translation>neznámá poloha %1</translation>
    </message>
    <message>
        <source>Move the robot</source>
        <translation>Pohyb robotu</translation>
    </message>
    <message>
        <source>Move the arm to %1 now?</source>
        <translation>Přesunout rameno nyní do %1?</translation>
    </message>
    <message>
        <source>Running…</source>
        <translation>Běží…</translation>
    </message>
    <message>
        <source>Motion</source>
        <translation>Pohyb</translation>
    </message>
    <message>
        <source>Pose</source>
        <translation>Poloha</translation>
    </message>
    <message>
        <source>Move…</source>
        <translation>Přesunout…</translation>
    </message>
    <message>
        <source>Run an experiment</source>
        <translation>Spustit experiment</translation>
    </message>
    <message>
        <source>The brush motor runs during the experiment.</source>
        <translation>Během experimentu běží motor kartáče.</translation>
    </message>
    <message>
        <source>Start?</source>
        <translation>Spustit?</translation>
    </message>
    <message>
        <source>Calibrate tool…</source>
        <translation>Kalibrovat nástroj…</translation>
    </message>
    <message>
        <source>Experiments (thesis chapter 9)</source>
        <translation>Experimenty (kapitola 9 práce)</translation>
    </message>
    <message>
        <source>Experiment</source>
        <translation>Experiment</translation>
    </message>
    <message>
        <source>Output folder</source>
        <translation>Výstupní složka</translation>
    </message>
    <message>
        <source>Run…</source>
        <translation>Spustit…</translation>
    </message>
    <message>
        <source>Abort</source>
        <translation>Přerušit</translation>
    </message>
    <message>
        <source>Open output folder</source>
        <translation>Otevřít výstupní složku</translation>
    </message>
    <message>
        <source>The named poses (resources/poses.yaml)</source>
        <translation>Pojmenované polohy (resources/poses.yaml)</translation>
    </message>
    <message>
        <source>Measure the tool's mass and centre of mass (the arm moves, after confirmation)</source>
        <translation>Změří hmotnost a těžiště nástroje (rameno se po potvrzení pohne)</translation>
    </message>
    <message>
        <source>The procedures of the thesis's chapter 9</source>
        <translation>Postupy z 9. kapitoly práce</translation>
    </message>
    <message>
        <source>Each run writes a new subfolder here</source>
        <translation>Každý běh sem zapíše novou podsložku</translation>
    </message>
    <message>
        <source>Shows the experiment's plan and asks before anything moves</source>
        <translation>Ukáže plán experimentu a zeptá se, než se cokoli pohne</translation>
    </message>
    <message>
        <source>Ends the experiment; the arm holds where it is</source>
        <translation>Ukončí experiment; rameno zůstane stát, kde je</translation>
    </message>
    <message>
        <source>The last run's folder</source>
        <translation>Složka posledního běhu</translation>
    </message>
    <message>
        <source>%1 %</source>
        <translation>%1 %</translation>
    </message>
    <message>
        <source>waiting for confirmation</source>
        <translation>čeká na potvrzení</translation>
    </message>
    <message>
        <source>Phase: %1</source>
        <translation>Fáze: %1</translation>
    </message>
    <message>
        <source>Fix the marked parameter first</source>
        <translation>Nejprve opravte označený parametr</translation>
    </message>
    <message>
        <source>Acknowledge the stop first</source>
        <translation>Nejprve potvrďte zastavení</translation>
    </message>
    <message>
        <source>Moves the arm to the pose (asks first)</source>
        <translation>Přesune rameno do polohy (nejdřív se zeptá)</translation>
    </message>
    <message>
        <source>Waiting for confirmation…</source>
        <translation>Čeká na potvrzení…</translation>
    </message>
</context>
<context>
    <name>capek::console::HelpMenu</name>
    <message>
        <source>About Capek Console</source>
        <translation>O programu Capek Console</translation>
    </message>
    <message>
        <source>Keyboard shortcuts</source>
        <translation>Klávesové zkratky</translation>
    </message>
    <message>
        <source>Operator guide</source>
        <translation>Příručka operátora</translation>
    </message>
    <message>
        <source>3D view: mouse controls</source>
        <translation>3D pohled: ovládání myší</translation>
    </message>
    <message>
        <source>&lt;p&gt;The operator console of the KUKA LBR iiwa 7 shoe-cleaning cell.&lt;/p&gt;</source>
        <translation>&lt;p&gt;Operátorská konzole buňky pro čištění bot s robotem KUKA LBR iiwa 7.&lt;/p&gt;</translation>
    </message>
    <message>
        <source>Version</source>
        <translation>Verze</translation>
    </message>
    <message>
        <source>Build</source>
        <translation>Sestavení</translation>
    </message>
    <message>
        <source>%1, built %2 %3</source>
        <translation>%1, sestaveno %2 %3</translation>
    </message>
    <message>
        <source>Qt</source>
        <translation>Qt</translation>
    </message>
    <message>
        <source>%1 (built with %2)</source>
        <translation>%1 (sestaveno s %2)</translation>
    </message>
    <message>
        <source>Connection</source>
        <translation>Spojení</translation>
    </message>
    <message>
        <source>Esc</source>
        <translation>Esc</translation>
    </message>
    <message>
        <source>Software stop, from any window of the console (not the hardware emergency stop)</source>
        <translation>Softwarové zastavení z kteréhokoli okna konzole (není to hardwarové nouzové zastavení)</translation>
    </message>
    <message>
        <source>F1</source>
        <translation>F1</translation>
    </message>
    <message>
        <source>This operator guide</source>
        <translation>Tato příručka operátora</translation>
    </message>
    <message>
        <source>Alt+F, Alt+V, Alt+L, Alt+S, Alt+H</source>
        <translation>Alt+S, Alt+Z, Alt+J, Alt+N, Alt+V</translation>
    </message>
    <message>
        <source>The menus: File, View, Language, Settings, Help</source>
        <translation>Nabídky: Soubor, Zobrazit, Jazyk, Nastavení, Nápověda</translation>
    </message>
    <message>
        <source>Tab, Shift+Tab</source>
        <translation>Tab, Shift+Tab</translation>
    </message>
    <message>
        <source>The next or previous field or button</source>
        <translation>Další nebo předchozí pole či tlačítko</translation>
    </message>
    <message>
        <source>Space</source>
        <translation>Mezerník</translation>
    </message>
    <message>
        <source>Presses the focused button</source>
        <translation>Stiskne vybrané tlačítko</translation>
    </message>
    <message>
        <source>Y, N (in a confirmation)</source>
        <translation>A, N (v potvrzení)</translation>
    </message>
    <message>
        <source>Yes, No; Esc or Enter answers No (the default)</source>
        <translation>Ano, Ne; Esc nebo Enter odpoví Ne (výchozí)</translation>
    </message>
    <message>
        <source>&lt;h3&gt;Start&lt;/h3&gt;&lt;p&gt;The console starts on the embedded simulated cell, or on the robot with &lt;tt&gt;--robot HOST[:PORT]&lt;/tt&gt;. The banner at the top says whether the robot runs or is stopped. On the robot, run &lt;b&gt;Settings → Check connection…&lt;/b&gt; before the first move: nothing moves during the check. The stiffness editor offers the settings file used last; nothing is applied until you press Apply.&lt;/p&gt;</source>
        <translation>&lt;h3&gt;Spuštění&lt;/h3&gt;&lt;p&gt;Konzole se spouští s vestavěnou simulovanou buňkou, nebo s robotem pomocí &lt;tt&gt;--robot HOST[:PORT]&lt;/tt&gt;. Pruh nahoře ukazuje, zda robot běží, nebo je zastaven. U robotu před prvním pohybem spusťte &lt;b&gt;Nastavení → Zkontrolovat spojení…&lt;/b&gt;: během kontroly se nic nepohne. Editor tuhosti nabídne naposledy použitý soubor nastavení; nic se nepoužije, dokud nestisknete Použít.&lt;/p&gt;</translation>
    </message>
    <message>
        <source>&lt;h3&gt;Stop and acknowledge&lt;/h3&gt;&lt;p&gt;&lt;b&gt;SOFTWARE STOP (Esc)&lt;/b&gt; latches a stop: the arm holds. It is not the emergency stop: in danger use the smartPAD's or the cell's emergency stop. After any stop, release and reset the emergency stop, then press &lt;b&gt;Acknowledge&lt;/b&gt;. Nothing asked before the stop continues by itself.&lt;/p&gt;</source>
        <translation>&lt;h3&gt;Zastavení a potvrzení&lt;/h3&gt;&lt;p&gt;&lt;b&gt;SOFTWAROVÉ ZASTAVENÍ (Esc)&lt;/b&gt; zastaví a zastavení drží: rameno stojí. Není to nouzové zastavení: v nebezpečí použijte nouzové zastavení na smartPADu nebo v buňce. Po každém zastavení uvolněte a resetujte nouzové zastavení a stiskněte &lt;b&gt;Potvrdit&lt;/b&gt;. Nic, co bylo požadováno před zastavením, samo nepokračuje.&lt;/p&gt;</translation>
    </message>
    <message>
        <source>&lt;h3&gt;Calibration&lt;/h3&gt;&lt;p&gt;&lt;b&gt;Calibrate tool…&lt;/b&gt; measures the tool's mass, centre of mass and offsets. The wizard moves the arm pose by pose, each move confirmed with its target shown in blue. Keep the tool free: nothing may touch it. Save or Apply the result at the end.&lt;/p&gt;</source>
        <translation>&lt;h3&gt;Kalibrace&lt;/h3&gt;&lt;p&gt;&lt;b&gt;Kalibrovat nástroj…&lt;/b&gt; změří hmotnost nástroje, jeho těžiště a posuny. Průvodce přesouvá rameno z polohy do polohy, každý přesun potvrdíte a jeho cíl je zobrazen modře. Nástroj musí být volný: nic se ho nesmí dotýkat. Na konci výsledek uložte nebo použijte.&lt;/p&gt;</translation>
    </message>
    <message>
        <source>&lt;h3&gt;Recording&lt;/h3&gt;&lt;p&gt;In &lt;b&gt;Recording&lt;/b&gt; choose a folder and start: every control cycle goes to samples.csv, with meta.json beside it. Experiments and cleanings record their own runs as well.&lt;/p&gt;</source>
        <translation>&lt;h3&gt;Záznam&lt;/h3&gt;&lt;p&gt;V záložce &lt;b&gt;Záznam&lt;/b&gt; zvolte složku a spusťte: každý řídicí cyklus se zapíše do samples.csv, vedle něj meta.json. Experimenty a čištění zaznamenávají své běhy také samy.&lt;/p&gt;</translation>
    </message>
    <message>
        <source>Left drag</source>
        <translation>Tažení levým tlačítkem</translation>
    </message>
    <message>
        <source>Orbits the view around its centre</source>
        <translation>Otáčí pohledem kolem jeho středu</translation>
    </message>
    <message>
        <source>Right or middle drag</source>
        <translation>Tažení pravým nebo prostředním tlačítkem</translation>
    </message>
    <message>
        <source>Pans the view</source>
        <translation>Posouvá pohled</translation>
    </message>
    <message>
        <source>Wheel</source>
        <translation>Kolečko</translation>
    </message>
    <message>
        <source>Zooms in and out</source>
        <translation>Přibližuje a oddaluje</translation>
    </message>
    <message>
        <source>&lt;p&gt;The arm is drawn from the measured joints, the commanded arm as a translucent ghost, a target the console asks about in blue, and the external force as an arrow at the flange.&lt;/p&gt;</source>
        <translation>&lt;p&gt;Rameno je kresleno podle změřených kloubů, přikázané rameno jako průsvitný duch, cíl, na který se konzole ptá, modře a vnější síla jako šipka u příruby.&lt;/p&gt;</translation>
    </message>
    <message>
        <source>Close</source>
        <translation>Zavřít</translation>
    </message>
    <message>
        <source>&amp;Help</source>
        <translation>Nápo&amp;věda</translation>
    </message>
    <message>
        <source>Operator &amp;guide</source>
        <translation>&amp;Příručka operátora</translation>
    </message>
    <message>
        <source>&amp;Keyboard shortcuts</source>
        <translation>&amp;Klávesové zkratky</translation>
    </message>
    <message>
        <source>3D view: &amp;mouse controls</source>
        <translation>3D pohled: ovládání &amp;myší</translation>
    </message>
    <message>
        <source>&amp;About Capek Console</source>
        <translation>&amp;O programu Capek Console</translation>
    </message>
    <message>
        <source>Ctrl+O</source>
        <translation>Ctrl+O</translation>
    </message>
    <message>
        <source>Open a recording to replay it</source>
        <translation>Otevře záznam k přehrání</translation>
    </message>
    <message>
        <source>Ctrl+Q</source>
        <translation>Ctrl+Q</translation>
    </message>
    <message>
        <source>Quit (asks first while a recording, an experiment, a calibration or a cleaning runs)</source>
        <translation>Ukončí konzoli (nejdřív se zeptá, běží-li záznam, experiment, kalibrace nebo čištění)</translation>
    </message>
    <message>
        <source>&lt;h3&gt;Experiments&lt;/h3&gt;&lt;p&gt;In &lt;b&gt;Experiments&lt;/b&gt; choose a pose or an experiment. Parameters are checked as you type (a red field is out of range). &lt;b&gt;Move…&lt;/b&gt; and &lt;b&gt;Run…&lt;/b&gt; ask first, naming the target pose, its joints and the duration, and show the target in blue in the 3D view. &lt;b&gt;Abort&lt;/b&gt; holds the arm; the results go to the output folder (report.md, summary.json, samples.csv).&lt;/p&gt;</source>
        <translation>&lt;h3&gt;Experimenty&lt;/h3&gt;&lt;p&gt;V záložce &lt;b&gt;Experimenty&lt;/b&gt; zvolte polohu nebo experiment. Parametry se kontrolují při psaní (červené pole je mimo rozsah). &lt;b&gt;Přesunout…&lt;/b&gt; a &lt;b&gt;Spustit…&lt;/b&gt; se nejdřív zeptají, uvedou cílovou polohu, její klouby a dobu trvání a cíl ukážou modře ve 3D pohledu. &lt;b&gt;Přerušit&lt;/b&gt; rameno zastaví; výsledky jsou ve výstupní složce (report.md, summary.json, samples.csv).&lt;/p&gt;</translation>
    </message>
    <message>
        <source>&lt;h3&gt;Cleaning&lt;/h3&gt;&lt;p&gt;In &lt;b&gt;Cleaning&lt;/b&gt;, &lt;b&gt;Preview&lt;/b&gt; plans the strokes over the shoe (nothing moves). Starting asks with the strokes, the time and the force; the brush runs while the arm presses the shoe. The coverage is drawn green (brushed) and red. After a stop, acknowledge it and the console asks whether to resume.&lt;/p&gt;</source>
        <translation>&lt;h3&gt;Čištění&lt;/h3&gt;&lt;p&gt;V záložce &lt;b&gt;Čištění&lt;/b&gt; &lt;b&gt;Náhled&lt;/b&gt; naplánuje tahy po botě (nic se nepohne). Spuštění se zeptá s počtem tahů, dobou a silou; kartáč běží, zatímco rameno tlačí na botu. Pokrytí je vykresleno zeleně (vykartáčováno) a červeně. Po zastavení ho potvrďte a konzole se zeptá, zda pokračovat.&lt;/p&gt;</translation>
    </message>
</context>
<context>
    <name>capek::console::MainWindow</name>
    <message>
        <source>Capek Console — %1</source>
        <translation>Konzole Čapek — %1</translation>
    </message>
    <message>
        <source>Main toolbar</source>
        <translation>Hlavní lišta</translation>
    </message>
    <message>
        <source>SOFTWARE STOP (Esc)</source>
        <translation>SOFTWAROVÉ ZASTAVENÍ (Esc)</translation>
    </message>
    <message>
        <source>Software stop: the console latches a stop; this is not the hardware emergency stop</source>
        <translation>Softwarové zastavení: konzole zastaví a zablokuje pohyb; nejde o hardwarové nouzové zastavení</translation>
    </message>
    <message>
        <source>Acknowledge</source>
        <translation>Potvrdit</translation>
    </message>
    <message>
        <source>3D view</source>
        <translation>3D pohled</translation>
    </message>
    <message>
        <source>Recording</source>
        <translation>Záznam</translation>
    </message>
    <message>
        <source>Open recording</source>
        <translation>Otevřít záznam</translation>
    </message>
    <message>
        <source>Sample records (*.csv);;All files (*)</source>
        <translation>Záznamy vzorků (*.csv);;Všechny soubory (*)</translation>
    </message>
    <message>
        <source>Safety</source>
        <translation>Bezpečnost</translation>
    </message>
    <message>
        <source>Stiffness</source>
        <translation>Tuhost</translation>
    </message>
    <message>
        <source>Experiments</source>
        <translation>Experimenty</translation>
    </message>
    <message>
        <source>Cleaning</source>
        <translation>Čištění</translation>
    </message>
    <message>
        <source>Brush</source>
        <translation>Kartáč</translation>
    </message>
    <message>
        <source>Connection</source>
        <translation>Spojení</translation>
    </message>
    <message>
        <source>&amp;File</source>
        <translation>&amp;Soubor</translation>
    </message>
    <message>
        <source>&amp;Open recording…</source>
        <translation>&amp;Otevřít záznam…</translation>
    </message>
    <message>
        <source>&amp;Quit</source>
        <translation>&amp;Konec</translation>
    </message>
    <message>
        <source>&amp;View</source>
        <translation>&amp;Zobrazit</translation>
    </message>
    <message>
        <source>&amp;Language</source>
        <translation>&amp;Jazyk</translation>
    </message>
    <message>
        <source>&amp;Settings</source>
        <translation>&amp;Nastavení</translation>
    </message>
    <message>
        <source>OpenGL plot series (from the next start)</source>
        <translation>Grafy přes OpenGL (od příštího spuštění)</translation>
    </message>
    <message>
        <source>Check connection…</source>
        <translation>Zkontrolovat spojení…</translation>
    </message>
    <message>
        <source>Over FRI only (--robot): a monitor-only check of the robot and its link</source>
        <translation>Jen přes FRI (--robot): kontrola robota a spojení bez pohybu</translation>
    </message>
    <message>
        <source>A monitor-only check of the robot and its link before anything moves (nothing moves)</source>
        <translation>Kontrola robota a spojení před prvním pohybem (nic se nepohne)</translation>
    </message>
    <message>
        <source>Calibrate tool…</source>
        <translation>Kalibrovat nástroj…</translation>
    </message>
    <message>
        <source>Measure the tool's mass, centre of mass and offsets (the arm moves, after confirmation)</source>
        <translation>Změřit hmotnost, těžiště a offsety nástroje (rameno se pohybuje, po potvrzení)</translation>
    </message>
    <message>
        <source>Settings %1</source>
        <translation>Nastavení %1</translation>
    </message>
    <message>
        <source>Session t = %1 s</source>
        <translation>Relace t = %1 s</translation>
    </message>
    <message>
        <source>The console session's clock; a console recording's t_s column is the same clock</source>
        <translation>Hodiny relace konzole; sloupec t_s záznamu z konzole běží podle týchž hodin</translation>
    </message>
    <message>
        <source>● REC %1</source>
        <translation>● ZÁZNAM %1</translation>
    </message>
    <message>
        <source>the recording to %1 is stopped</source>
        <translation>záznam do %1 se zastaví</translation>
    </message>
    <message>
        <source>the experiment is aborted</source>
        <translation>experiment se přeruší</translation>
    </message>
    <message>
        <source>the tool calibration is aborted</source>
        <translation>kalibrace nástroje se přeruší</translation>
    </message>
    <message>
        <source>the shoe cleaning is aborted</source>
        <translation>čištění boty se přeruší</translation>
    </message>
    <message>
        <source>Quit Capek Console?</source>
        <translation>Ukončit Capek Console?</translation>
    </message>
    <message>
        <source>Quitting now: %1. The arm holds where it is when the console ends.

Quit anyway?</source>
        <translation>Ukončení teď: %1. Po ukončení konzole rameno zůstane stát, kde je.

Přesto ukončit?</translation>
    </message>
</context>
<context>
    <name>capek::console::PlotPanel</name>
    <message>
        <source>Window</source>
        <translation>Okno</translation>
    </message>
    <message>
        <source>Resume</source>
        <translation>Pokračovat</translation>
    </message>
    <message>
        <source>Pause</source>
        <translation>Pozastavit</translation>
    </message>
    <message>
        <source>PAUSED — the plots stand still at t = %1 s while the robot runs on; Resume follows it live</source>
        <translation>POZASTAVENO — grafy stojí na t = %1 s, robot ale běží dál; Pokračovat je opět ukáže živě</translation>
    </message>
    <message>
        <source>Scroll back</source>
        <translation>Posun zpět</translation>
    </message>
    <message>
        <source>How many seconds the plots show</source>
        <translation>Kolik sekund grafy ukazují</translation>
    </message>
    <message>
        <source>Freezes the plots (control and recording go on); then scroll back</source>
        <translation>Zastaví grafy (řízení i záznam běží dál); pak se dá posouvat zpět</translation>
    </message>
    <message>
        <source>Back in time while paused, in 0.1 s steps</source>
        <translation>Zpět v čase při pozastavení, po 0,1 s</translation>
    </message>
    <message>
        <source>Wrench at the flange (tool-compensated) [N, Nm]</source>
        <translation>Síly a momenty na přírubě (kompenzace nástroje) [N, Nm]</translation>
    </message>
    <message>
        <source>External joint torques τ_ext [Nm]</source>
        <translation>Vnější momenty v kloubech τ_ext [Nm]</translation>
    </message>
    <message>
        <source>Joint positions [°]</source>
        <translation>Polohy kloubů [°]</translation>
    </message>
    <message>
        <source>Deflection x_d (light) and p − r (dark) [mm]</source>
        <translation>Výchylka x_d (světle) a p − r (tmavě) [mm]</translation>
    </message>
    <message>
        <source>Wrench</source>
        <translation>Síly</translation>
    </message>
    <message>
        <source>τ_ext</source>
        <translation>τ_ext</translation>
    </message>
    <message>
        <source>Deflection</source>
        <translation>Výchylka</translation>
    </message>
    <message>
        <source>Joints</source>
        <translation>Klouby</translation>
    </message>
    <message>
        <source>time [s]</source>
        <translation>čas [s]</translation>
    </message>
    <message>
        <source>The curves this plot shows</source>
        <translation>Křivky, které tento graf ukazuje</translation>
    </message>
</context>
<context>
    <name>capek::console::RecordingPanel</name>
    <message>
        <source>Recording folder</source>
        <translation>Složka záznamů</translation>
    </message>
    <message>
        <source>Recording (CSV + meta.json)</source>
        <translation>Záznam (CSV + meta.json)</translation>
    </message>
    <message>
        <source>Folder</source>
        <translation>Složka</translation>
    </message>
    <message>
        <source>Browse…</source>
        <translation>Procházet…</translation>
    </message>
    <message>
        <source>Each recording goes into a new subfolder of this one</source>
        <translation>Každý záznam jde do nové podsložky této složky</translation>
    </message>
    <message>
        <source>Choose the folder</source>
        <translation>Vybrat složku</translation>
    </message>
    <message>
        <source>Every sample into samples.csv, the run's settings into meta.json</source>
        <translation>Každý vzorek do samples.csv, nastavení běhu do meta.json</translation>
    </message>
    <message>
        <source>Samples the recorder could not keep; anything but 0 means a gap in the file</source>
        <translation>Vzorky, které záznam nestihl uložit; cokoli jiného než 0 znamená mezeru v souboru</translation>
    </message>
    <message>
        <source>Stop recording</source>
        <translation>Zastavit záznam</translation>
    </message>
    <message>
        <source>Start recording</source>
        <translation>Spustit záznam</translation>
    </message>
    <message>
        <source>Recording to %1</source>
        <translation>Zaznamenává se do %1</translation>
    </message>
    <message>
        <source>Not recording</source>
        <translation>Nezaznamenává se</translation>
    </message>
    <message>
        <source>Last recording: %1</source>
        <translation>Poslední záznam: %1</translation>
    </message>
    <message>
        <source>Samples: %1</source>
        <translation>Vzorky: %1</translation>
    </message>
    <message>
        <source>Drops: %1</source>
        <translation>Ztracené: %1</translation>
    </message>
    <message>
        <source>File size: %1</source>
        <translation>Velikost souboru: %1</translation>
    </message>
</context>
<context>
    <name>capek::console::ReplayPlots</name>
    <message>
        <source>Wrench at the flange (raw, no controller columns) [N, Nm]</source>
        <translation>Síla a moment na přírubě (surové, bez sloupců regulátoru) [N, Nm]</translation>
    </message>
    <message>
        <source>Wrench at the flange (tool-compensated) [N, Nm]</source>
        <translation>Síly a momenty na přírubě (kompenzace nástroje) [N, Nm]</translation>
    </message>
    <message>
        <source>External joint torques τ_ext [Nm]</source>
        <translation>Vnější momenty v kloubech τ_ext [Nm]</translation>
    </message>
    <message>
        <source>Deflection x_d (light) and p − r (dark) [mm]</source>
        <translation>Výchylka x_d (světle) a p − r (tmavě) [mm]</translation>
    </message>
    <message>
        <source>Joint positions [°]</source>
        <translation>Polohy kloubů [°]</translation>
    </message>
    <message>
        <source>time [s]</source>
        <translation>čas [s]</translation>
    </message>
</context>
<context>
    <name>capek::console::ReplayWindow</name>
    <message>
        <source>Replay — %1</source>
        <translation>Přehrávání — %1</translation>
    </message>
    <message>
        <source>Opening %1…</source>
        <translation>Otevírá se %1…</translation>
    </message>
    <message>
        <source>Not opened: %1 has no rows</source>
        <translation>Neotevřeno: %1 nemá žádné řádky</translation>
    </message>
    <message>
        <source>Not opened: %1</source>
        <translation>Neotevřeno: %1</translation>
    </message>
    <message>
        <source>Opened up to the last good line (%1 rows kept): %2</source>
        <translation>Otevřeno po poslední dobrý řádek (ponecháno řádků: %1): %2</translation>
    </message>
    <message>
        <source>The last line was cut off and is left out: %1</source>
        <translation>Poslední řádek je useknutý a je vynechán: %1</translation>
    </message>
    <message>
        <source>Second recording not opened: %1</source>
        <translation>Druhý záznam neotevřen: %1</translation>
    </message>
    <message>
        <source>Second recording opened up to the last good line: %1</source>
        <translation>Druhý záznam otevřen po poslední dobrý řádek: %1</translation>
    </message>
    <message>
        <source>(a recording lacks this mark: at t = 0)</source>
        <translation>(jeden ze záznamů tuto značku nemá: v t = 0)</translation>
    </message>
    <message>
        <source>second: %1, shifted %2 s %3</source>
        <translation>druhý: %1, posunut o %2 s %3</translation>
    </message>
    <message>
        <source>t = %1 s / %2 s</source>
        <translation>t = %1 s / %2 s</translation>
    </message>
    <message>
        <source>row %1</source>
        <translation>řádek %1</translation>
    </message>
    <message>
        <source>brush on</source>
        <translation>kartáč zapnut</translation>
    </message>
    <message>
        <source>brush off</source>
        <translation>kartáč vypnut</translation>
    </message>
    <message>
        <source>E-STOP</source>
        <translation>NOUZOVÉ ZASTAVENÍ</translation>
    </message>
    <message>
        <source>fault %1</source>
        <translation>porucha %1</translation>
    </message>
    <message>
        <source>no fault</source>
        <translation>bez poruchy</translation>
    </message>
    <message>
        <source>nothing to export</source>
        <translation>není co exportovat</translation>
    </message>
    <message>
        <source>cannot write %1</source>
        <translation>nelze zapsat %1</translation>
    </message>
    <message>
        <source>Second recording</source>
        <translation>Druhý záznam</translation>
    </message>
    <message>
        <source>Sample records (*.csv);;All files (*)</source>
        <translation>Záznamy vzorků (*.csv);;Všechny soubory (*)</translation>
    </message>
    <message>
        <source>Export the visible range as PNG</source>
        <translation>Export viditelného úseku do PNG</translation>
    </message>
    <message>
        <source>PNG images (*.png)</source>
        <translation>Obrázky PNG (*.png)</translation>
    </message>
    <message>
        <source>Saved %1</source>
        <translation>Uloženo %1</translation>
    </message>
    <message>
        <source>Not saved: %1</source>
        <translation>Neuloženo: %1</translation>
    </message>
    <message>
        <source>Export the visible range as CSV</source>
        <translation>Export viditelného úseku do CSV</translation>
    </message>
    <message>
        <source>Sample records (*.csv)</source>
        <translation>Záznamy vzorků (*.csv)</translation>
    </message>
    <message>
        <source>Saved %1 rows to %2</source>
        <translation>Uloženo řádků: %1 do %2</translation>
    </message>
    <message>
        <source>Pause</source>
        <translation>Pozastavit</translation>
    </message>
    <message>
        <source>Play</source>
        <translation>Přehrát</translation>
    </message>
    <message>
        <source>Speed</source>
        <translation>Rychlost</translation>
    </message>
    <message>
        <source>Window</source>
        <translation>Okno</translation>
    </message>
    <message>
        <source>whole</source>
        <translation>celý</translation>
    </message>
    <message>
        <source>Second recording…</source>
        <translation>Druhý záznam…</translation>
    </message>
    <message>
        <source>aligned</source>
        <translation>zarovnat</translation>
    </message>
    <message>
        <source>at t = 0</source>
        <translation>v t = 0</translation>
    </message>
    <message>
        <source>at brush on</source>
        <translation>na zapnutí kartáče</translation>
    </message>
    <message>
        <source>at the first fault</source>
        <translation>na první poruchu</translation>
    </message>
    <message>
        <source>at the first e-stop</source>
        <translation>na první nouzové zastavení</translation>
    </message>
    <message>
        <source>3D view (replay)</source>
        <translation>3D pohled (přehrávání)</translation>
    </message>
    <message>
        <source>Recording</source>
        <translation>Záznam</translation>
    </message>
    <message>
        <source>Report</source>
        <translation>Zpráva</translation>
    </message>
    <message>
        <source>&amp;File</source>
        <translation>&amp;Soubor</translation>
    </message>
    <message>
        <source>Open a second recording…</source>
        <translation>Otevřít druhý záznam…</translation>
    </message>
    <message>
        <source>Export the visible range as PNG…</source>
        <translation>Exportovat viditelný úsek do PNG…</translation>
    </message>
    <message>
        <source>Export the visible range as CSV…</source>
        <translation>Exportovat viditelný úsek do CSV…</translation>
    </message>
    <message>
        <source>&amp;Close</source>
        <translation>&amp;Zavřít</translation>
    </message>
</context>
<context>
    <name>capek::console::SafetyPanel</name>
    <message>
        <source>Safety state</source>
        <translation>Stav bezpečnosti</translation>
    </message>
    <message>
        <source>smartPAD e-stop</source>
        <translation>Nouzové zastavení smartPADu</translation>
    </message>
    <message>
        <source>External e-stop, channel A (signals 1, 2)</source>
        <translation>Externí nouzové zastavení, kanál A (signály 1, 2)</translation>
    </message>
    <message>
        <source>External e-stop, channel B (signals 10, 11)</source>
        <translation>Externí nouzové zastavení, kanál B (signály 10, 11)</translation>
    </message>
    <message>
        <source>Partner robot circuit</source>
        <translation>Okruh partnerského robotu</translation>
    </message>
    <message>
        <source>Robot safety state</source>
        <translation>Bezpečnostní stav robotu</translation>
    </message>
    <message>
        <source>Operation mode</source>
        <translation>Provozní režim</translation>
    </message>
    <message>
        <source>Drives (A1…A7)</source>
        <translation>Pohony (A1…A7)</translation>
    </message>
    <message>
        <source>Link session</source>
        <translation>Relace spojení</translation>
    </message>
    <message>
        <source>Link quality</source>
        <translation>Kvalita spojení</translation>
    </message>
    <message>
        <source>Supervisor (latched)</source>
        <translation>Dohled (zablokováno)</translation>
    </message>
    <message>
        <source>Stop causes now</source>
        <translation>Příčiny zastavení nyní</translation>
    </message>
    <message>
        <source>Simulated cell: hardware inputs</source>
        <translation>Simulovaná buňka: hardwarové vstupy</translation>
    </message>
    <message>
        <source>Simulated cell: hardware inputs (not available over FRI)</source>
        <translation>Simulovaná buňka: hardwarové vstupy (přes FRI nedostupné)</translation>
    </message>
    <message>
        <source>Press smartPAD e-stop</source>
        <translation>Stisknout e-stop smartPADu</translation>
    </message>
    <message>
        <source>Open external channel A</source>
        <translation>Rozpojit externí kanál A</translation>
    </message>
    <message>
        <source>Open external channel B</source>
        <translation>Rozpojit externí kanál B</translation>
    </message>
    <message>
        <source>Press partner's e-stop</source>
        <translation>Stisknout e-stop partnera</translation>
    </message>
    <message>
        <source>Jumper plug fitted (robots apart)</source>
        <translation>Propojka zasunuta (bez partnera)</translation>
    </message>
    <message>
        <source>The stop's first cause, kept until Acknowledge</source>
        <translation>První příčina zastavení, drží se až do potvrzení</translation>
    </message>
    <message>
        <source>What still stops the arm: Acknowledge succeeds once this is none</source>
        <translation>Co rameno stále zastavuje: potvrzení projde, až tu nebude nic</translation>
    </message>
    <message>
        <source>As if the smartPAD's emergency stop were pressed</source>
        <translation>Jako by bylo stisknuto nouzové zastavení smartPADu</translation>
    </message>
    <message>
        <source>As if the external e-stop's first circuit were open</source>
        <translation>Jako by byl rozpojen první okruh externího nouzového zastavení</translation>
    </message>
    <message>
        <source>As if the external e-stop's second circuit were open</source>
        <translation>Jako by byl rozpojen druhý okruh externího nouzového zastavení</translation>
    </message>
    <message>
        <source>As if the partner robot's emergency stop were pressed</source>
        <translation>Jako by bylo stisknuto nouzové zastavení partnerského robota</translation>
    </message>
    <message>
        <source>Without the plug and without the cross-link the partner circuit is open</source>
        <translation>Bez propojky a bez vzájemného propojení robotů je okruh partnera rozpojen</translation>
    </message>
    <message>
        <source>The I/O box's signals as the robot reports them, live</source>
        <translation>Signály I/O boxu, jak je robot právě hlásí</translation>
    </message>
    <message>
        <source>I/O box (40 signals)</source>
        <translation>I/O box (40 signálů)</translation>
    </message>
    <message>
        <source>No.</source>
        <translation>Č.</translation>
    </message>
    <message>
        <source>Signal</source>
        <translation>Signál</translation>
    </message>
    <message>
        <source>Value</source>
        <translation>Hodnota</translation>
    </message>
    <message>
        <source>PRESSED</source>
        <translation>STISKNUTO</translation>
    </message>
    <message>
        <source>released</source>
        <translation>uvolněno</translation>
    </message>
    <message>
        <source>OPEN (stop)</source>
        <translation>ROZPOJENO (stop)</translation>
    </message>
    <message>
        <source>closed</source>
        <translation>sepnuto</translation>
    </message>
    <message>
        <source>jumper plug</source>
        <translation>propojka</translation>
    </message>
    <message>
        <source>cross-link</source>
        <translation>křížové propojení</translation>
    </message>
    <message>
        <source>all %1</source>
        <translation>všechny %1</translation>
    </message>
    <message>
        <source>none</source>
        <translation>žádné</translation>
    </message>
</context>
<context>
    <name>capek::console::SettingsEditor</name>
    <message>
        <source>Load controller settings</source>
        <translation>Načíst nastavení regulátoru</translation>
    </message>
    <message>
        <source>YAML (*.yaml *.yml);;All files (*)</source>
        <translation>YAML (*.yaml *.yml);;Všechny soubory (*)</translation>
    </message>
    <message>
        <source>Save controller settings</source>
        <translation>Uložit nastavení regulátoru</translation>
    </message>
    <message>
        <source>YAML (*.yaml *.yml)</source>
        <translation>YAML (*.yaml *.yml)</translation>
    </message>
    <message>
        <source>Compliance controller</source>
        <translation>Regulátor poddajnosti</translation>
    </message>
    <message>
        <source>Mode</source>
        <translation>Režim</translation>
    </message>
    <message>
        <source>thesis (joint P regulator)</source>
        <translation>podle práce (P regulátor kloubů)</translation>
    </message>
    <message>
        <source>robust (Cartesian admittance)</source>
        <translation>robustní (kartézská admitance)</translation>
    </message>
    <message>
        <source>Stiffness K (x y z | rx ry rz)</source>
        <translation>Tuhost K (x y z | rx ry rz)</translation>
    </message>
    <message>
        <source>Joint gains K_p (A1…A7)</source>
        <translation>Zesílení kloubů K_p (A1…A7)</translation>
    </message>
    <message>
        <source>Virtual mass M (robust mode)</source>
        <translation>Virtuální hmotnost M (robustní režim)</translation>
    </message>
    <message>
        <source>Damping ratio ζ (robust mode)</source>
        <translation>Poměrný útlum ζ (robustní režim)</translation>
    </message>
    <message>
        <source>Force reference F_ref</source>
        <translation>Žádaná síla F_ref</translation>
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
        <translation>práce: P regulátor kloubů z bakalářské práce; robustní: kartézská admitance, stabilní při jakékoli tuhosti</translation>
    </message>
    <message>
        <source>Send these settings to the control loop, which takes them at its next cycle</source>
        <translation>Pošle toto nastavení řídicí smyčce, která ho převezme v příštím cyklu</translation>
    </message>
    <message>
        <source>Back to the settings the loop runs with</source>
        <translation>Zpět na nastavení, se kterým smyčka běží</translation>
    </message>
    <message>
        <source>Read settings from a YAML file into the editor; nothing is applied until Apply</source>
        <translation>Načte nastavení ze souboru YAML do editoru; nic se nepoužije, dokud nestisknete Použít</translation>
    </message>
    <message>
        <source>Write the editor's settings to a YAML file</source>
        <translation>Zapíše nastavení z editoru do souboru YAML</translation>
    </message>
    <message>
        <source>Apply</source>
        <translation>Použít</translation>
    </message>
    <message>
        <source>Revert</source>
        <translation>Vrátit</translation>
    </message>
    <message>
        <source>Load…</source>
        <translation>Načíst…</translation>
    </message>
    <message>
        <source>Save…</source>
        <translation>Uložit…</translation>
    </message>
    <message>
        <source>Last used: %1</source>
        <translation>Naposledy použito: %1</translation>
    </message>
    <message>
        <source>Load</source>
        <translation>Načíst</translation>
    </message>
    <message>
        <source>Load it into the editor; the loop keeps its settings until Apply</source>
        <translation>Načte ho do editoru; smyčka si ponechá své nastavení až do Použít</translation>
    </message>
    <message>
        <source>Dismiss</source>
        <translation>Zavřít nabídku</translation>
    </message>
    <message>
        <source>Applied at t = %1 s</source>
        <translation>Použito v čase t = %1 s</translation>
    </message>
    <message>
        <source>stiffness %1</source>
        <translation>tuhost %1</translation>
    </message>
    <message>
        <source>joint gain K_p A%1</source>
        <translation>zesílení kloubu K_p A%1</translation>
    </message>
    <message>
        <source>virtual mass %1</source>
        <translation>virtuální hmotnost %1</translation>
    </message>
    <message>
        <source>damping ratio %1</source>
        <translation>poměrné tlumení %1</translation>
    </message>
    <message>
        <source>force reference %1</source>
        <translation>požadovaná síla %1</translation>
    </message>
    <message>
        <source>How hard the tool resists being pushed on this axis (robust mode): lower is softer</source>
        <translation>Jak silně se nástroj brání zatlačení v této ose (robustní režim): nižší je poddajnější</translation>
    </message>
    <message>
        <source>The joint's position gain in the thesis's regulator (thesis mode): higher follows the force faster</source>
        <translation>Polohové zesílení kloubu v regulátoru z práce (režim práce): vyšší sleduje sílu rychleji</translation>
    </message>
    <message>
        <source>The admittance's virtual mass on this axis (robust mode): lower reacts faster</source>
        <translation>Virtuální hmotnost admitance v této ose (robustní režim): nižší reaguje rychleji</translation>
    </message>
    <message>
        <source>The damping ratio on this axis (robust mode): 1 settles without overshoot</source>
        <translation>Poměrný útlum v této ose (robustní režim): 1 se ustálí bez překmitu</translation>
    </message>
    <message>
        <source>The force or torque the tool is held at on this axis</source>
        <translation>Síla nebo moment, na kterém je nástroj v této ose držen</translation>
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
        <translation>%1: musí být konečné číslo</translation>
    </message>
    <message>
        <source>%1: %2 is above the maximum %3</source>
        <translation>%1: %2 je nad maximem %3</translation>
    </message>
    <message>
        <source>%1: %2 is below the minimum %3</source>
        <translation>%1: %2 je pod minimem %3</translation>
    </message>
    <message>
        <source>%1: '%2' is not a number</source>
        <translation>%1: „%2“ není číslo</translation>
    </message>
    <message>
        <source>Problems (%1): fix them to apply</source>
        <translation>Chyby (%1): opravte je, pak lze použít</translation>
    </message>
    <message>
        <source>Not applied</source>
        <translation>Nepoužito</translation>
    </message>
    <message>
        <source>Applying…</source>
        <translation>Používá se…</translation>
    </message>
    <message>
        <source>Active settings: %1 — edited: %2 (not applied)</source>
        <translation>Aktivní nastavení: %1 — upravené: %2 (nepoužito)</translation>
    </message>
    <message>
        <source>Active settings: %1</source>
        <translation>Aktivní nastavení: %1</translation>
    </message>
    <message>
        <source>the edited settings are not valid: %1</source>
        <translation>upravené nastavení není platné: %1</translation>
    </message>
</context>
<context>
    <name>capek::console::StopBanner</name>
    <message>
        <source>Acknowledge</source>
        <translation>Potvrdit</translation>
    </message>
    <message>
        <source>Clears a latched stop once its cause is gone (resets the cabinet first)</source>
        <translation>Zruší zablokované zastavení, jakmile pomine příčina (nejprve resetuje rozvaděč)</translation>
    </message>
    <message>
        <source>Datagrams refused: %1</source>
        <translation>Odmítnuté datagramy: %1</translation>
    </message>
    <message>
        <source>WAITING for the robot's FRI session</source>
        <translation>ČEKÁ na relaci FRI robotu</translation>
    </message>
    <message>
        <source>T1: the flange at most %1 mm/s</source>
        <translation>T1: příruba nejvýše %1 mm/s</translation>
    </message>
    <message>
        <source>REFUSED: the robot's FRI period is %1 ms, at which the console's settings are not valid</source>
        <translation>ODMÍTNUTO: perioda FRI robotu je %1 ms a nastavení konzole pro ni neplatí</translation>
    </message>
    <message>
        <source>Nothing is commanded: the robot is answered with its own position. %1. Change the settings, or the FRI application's send period, and start it again.</source>
        <translation>Nic se neřídí: robotu se odpovídá jeho vlastní polohou. %1. Změňte nastavení nebo periodu odesílání aplikace FRI a spusťte ji znovu.</translation>
    </message>
    <message>
        <source>Start the FRI application on the smartPAD; nothing moves until it is commanding</source>
        <translation>Spusťte aplikaci FRI na smartPADu; nic se nepohne, dokud neřídí</translation>
    </message>
    <message>
        <source>WAITING FOR CONFIRMATION: %1</source>
        <translation>ČEKÁ SE NA POTVRZENÍ: %1</translation>
    </message>
    <message>
        <source>Nothing new starts until you answer the question; what runs goes on meanwhile</source>
        <translation>Dokud na otázku neodpovíte, nic nového se nespustí; co běží, běží dál</translation>
    </message>
    <message>
        <source>STOPPED: %1</source>
        <translation>ZASTAVENO: %1</translation>
    </message>
    <message>
        <source>No cause remains: Acknowledge lets motion resume</source>
        <translation>Žádná příčina nezbývá: po potvrzení se lze znovu pohybovat</translation>
    </message>
    <message>
        <source>Acknowledge refused: %1</source>
        <translation>Potvrzení odmítnuto: %1</translation>
    </message>
    <message>
        <source>Present now: %1</source>
        <translation>Nyní trvá: %1</translation>
    </message>
    <message>
        <source>the simulated cabinet's stop, which Acknowledge resets first</source>
        <translation>zastavení simulovaného rozvaděče, které potvrzení nejdřív zruší</translation>
    </message>
    <message>
        <source>Latched at %1 s: %2</source>
        <translation>Zablokováno v %1 s: %2</translation>
    </message>
    <message>
        <source>Latched: %1</source>
        <translation>Zablokováno: %1</translation>
    </message>
    <message>
        <source>RUNNING — shoe cleaning in progress</source>
        <translation>BĚŽÍ — probíhá čištění boty</translation>
    </message>
    <message>
        <source>Software stop (Esc) stops it; after the Acknowledge you are asked whether to resume</source>
        <translation>Softwarové zastavení (Esc) je zastaví; po potvrzení zastavení přijde dotaz, zda pokračovat</translation>
    </message>
    <message>
        <source>RUNNING — experiment in progress</source>
        <translation>CHOD — probíhá experiment</translation>
    </message>
    <message>
        <source>Software stop (Esc) aborts it</source>
        <translation>Softwarové zastavení (Esc) jej přeruší</translation>
    </message>
    <message>
        <source>RUNNING — tool calibration in progress</source>
        <translation>CHOD — probíhá kalibrace nástroje</translation>
    </message>
    <message>
        <source>RUNNING — moving to %1, %2 s left</source>
        <translation>CHOD — přesun do %1, zbývá %2 s</translation>
    </message>
    <message>
        <source>Software stop (Esc) stops the arm where it is</source>
        <translation>Softwarové zastavení (Esc) zastaví rameno, kde je</translation>
    </message>
    <message>
        <source>A question is open: %1</source>
        <translation>Otevřená otázka: %1</translation>
    </message>
    <message>
        <source>RUNNING — motion allowed</source>
        <translation>CHOD — pohyb povolen</translation>
    </message>
    <message>
        <source>No stop latched</source>
        <translation>Žádné zablokované zastavení</translation>
    </message>
    <message>
        <source>smartPAD e-stop pressed</source>
        <translation>nouzové zastavení smartPADu stisknuto</translation>
    </message>
    <message>
        <source>external e-stop open</source>
        <translation>externí nouzové zastavení rozpojeno</translation>
    </message>
    <message>
        <source>partner circuit open</source>
        <translation>okruh partnera rozpojen</translation>
    </message>
    <message>
        <source>cabinet: %1</source>
        <translation>rozvaděč: %1</translation>
    </message>
    <message>
        <source>Hardware e-stops: all released</source>
        <translation>Hardwarová nouzová zastavení: všechna uvolněna</translation>
    </message>
    <message>
        <source>Hardware: %1</source>
        <translation>Hardware: %1</translation>
    </message>
    <message>
        <source>● Recording to %1 — %2, %3 samples, %4 dropped</source>
        <translation>● Záznam do %1 — %2, %3 vzorků, %4 ztracených</translation>
    </message>
    <message>
        <source>RUNNING — planning the shoe's strokes (nothing moves yet)</source>
        <translation>BĚŽÍ — plánují se tahy po botě (zatím se nic nepohne)</translation>
    </message>
    <message>
        <source>The cleaning asks before anything moves; Software stop (Esc) stops it</source>
        <translation>Čištění se zeptá, než se cokoli pohne; softwarové zastavení (Esc) ho zastaví</translation>
    </message>
</context>
<context>
    <name>capek::console::TimingPanel</name>
    <message>
        <source>Connection and timing</source>
        <translation>Spojení a časování</translation>
    </message>
    <message>
        <source>The time the console takes for one cycle: control and publishing</source>
        <translation>Čas, který konzole potřebuje na jeden cyklus: řízení a předání dat</translation>
    </message>
    <message>
        <source>How far the interval between two states is from the period</source>
        <translation>O kolik se interval mezi dvěma stavy liší od periody</translation>
    </message>
    <message>
        <source>From a datagram's arrival to the reply sent</source>
        <translation>Od příchodu datagramu po odeslání odpovědi</translation>
    </message>
    <message>
        <source>The display's own copy: its drops affect neither control nor recording</source>
        <translation>Vlastní kopie pro zobrazení: její ztráty neovlivní řízení ani záznam</translation>
    </message>
    <message>
        <source>simulated cell, paced to the wall clock</source>
        <translation>simulovaná buňka, v reálném čase</translation>
    </message>
    <message>
        <source>simulated cell, as fast as it runs</source>
        <translation>simulovaná buňka, tak rychle, jak stíhá</translation>
    </message>
    <message>
        <source>Connected to: %1 (%2)</source>
        <translation>Připojeno k: %1 (%2)</translation>
    </message>
    <message>
        <source>Period: %1 ms</source>
        <translation>Perioda: %1 ms</translation>
    </message>
    <message>
        <source>Period: %1 ms (the robot's FRI period, followed)</source>
        <translation>Perioda: %1 ms (perioda FRI robotu, sledovaná)</translation>
    </message>
    <message>
        <source>Cycle cost: median %1 µs, p99 %2 µs</source>
        <translation>Doba cyklu: medián %1 µs, p99 %2 µs</translation>
    </message>
    <message>
        <source>Cycle jitter: median %1 µs, p99 %2 µs</source>
        <translation>Kolísání cyklu: medián %1 µs, p99 %2 µs</translation>
    </message>
    <message>
        <source>Session: %1, quality %2</source>
        <translation>Relace: %1, kvalita %2</translation>
    </message>
    <message>
        <source>Session: none — waiting for the robot (%1 lost so far)</source>
        <translation>Relace: žádná — čeká se na robot (dosud ztraceno %1×)</translation>
    </message>
    <message>
        <source>Reply latency: p50 %1 µs, p99.9 %2 µs (%3 replies, %4 late, %5 dropped)</source>
        <translation>Latence odpovědi: p50 %1 µs, p99,9 %2 µs (%3 odpovědí, %4 pozdě, %5 zahozeno)</translation>
    </message>
    <message>
        <source>Reply latency: — (no reply yet)</source>
        <translation>Latence odpovědi: — (zatím žádná odpověď)</translation>
    </message>
    <message>
        <source>Session: embedded, always commanding</source>
        <translation>Relace: vestavěná, vždy řídí</translation>
    </message>
    <message>
        <source>Link latency: — (embedded simulation, no network)</source>
        <translation>Zpoždění spojení: — (vestavěná simulace, bez sítě)</translation>
    </message>
    <message>
        <source>GUI: drains every %1 ms, %2 samples dropped by the GUI ring</source>
        <translation>GUI: vybírá každých %1 ms, %2 vzorků ztraceno v kruhu GUI</translation>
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
        <translation>%1: svorky: %2, pojmenovaný obvod: %3</translation>
    </message>
    <message>
        <source>external A</source>
        <translation>externí A</translation>
    </message>
    <message>
        <source>external B</source>
        <translation>externí B</translation>
    </message>
    <message>
        <source>partner</source>
        <translation>partner</translation>
    </message>
    <message>
        <source>open</source>
        <translation>rozpojeno</translation>
    </message>
    <message>
        <source>closed</source>
        <translation>sepnuto</translation>
    </message>
    <message>
        <source>active</source>
        <translation>aktivní</translation>
    </message>
    <message>
        <source>inactive</source>
        <translation>neaktivní</translation>
    </message>
    <message>
        <source>no monitoring message</source>
        <translation>žádná zpráva sledování</translation>
    </message>
    <message>
        <source>the controller sent nothing</source>
        <translation>řídicí jednotka nic neposlala</translation>
    </message>
    <message>
        <source>sendPeriod not reported</source>
        <translation>sendPeriod nehlášena</translation>
    </message>
    <message>
        <source>the controller's messages carry no sendPeriod</source>
        <translation>zprávy řídicí jednotky neobsahují sendPeriod</translation>
    </message>
    <message>
        <source>sendPeriod %1 ms × receiveMultiplier %2 = %3 ms (the controller settings' period: %4 ms)</source>
        <translation>sendPeriod %1 ms × receiveMultiplier %2 = %3 ms (perioda v nastavení regulátoru: %4 ms)</translation>
    </message>
    <message>
        <source>%1: a commanding session would be refused</source>
        <translation>%1: relace s řízením by byla odmítnuta</translation>
    </message>
    <message>
        <source>the loop runs at the session's period</source>
        <translation>smyčka běží s periodou relace</translation>
    </message>
    <message>
        <source>the loop follows the session's period (its settings say %1 ms; the filters are sized for the session's)</source>
        <translation>smyčka se řídí periodou relace (její nastavení uvádí %1 ms; filtry jsou navrženy pro periodu relace)</translation>
    </message>
    <message>
        <source>EXCELLENT %1 %, GOOD %2 %, FAIR %3 %, POOR %4 % of %5 states; last %6</source>
        <translation>EXCELLENT %1 %, GOOD %2 %, FAIR %3 %, POOR %4 % (počet stavů: %5); poslední %6</translation>
    </message>
    <message>
        <source>the session ended after %1 s: %2</source>
        <translation>relace skončila po %1 s: %2</translation>
    </message>
    <message>
        <source>the quality never reached GOOD: the controller would not allow commanding</source>
        <translation>kvalita nikdy nedosáhla GOOD: řídicí jednotka by řízení nepovolila</translation>
    </message>
    <message>
        <source>reached GOOD after %1 s, then fell below it in %2 states (a commanding session stops on it)</source>
        <translation>GOOD dosaženo po %1 s, pak kvalita klesla níž (počet stavů: %2; relace s řízením by se tím zastavila)</translation>
    </message>
    <message>
        <source>GOOD or better from %1 s on (the controller's own ramp-up before it)</source>
        <translation>GOOD nebo lepší od %1 s (předtím vlastní náběh řídicí jednotky)</translation>
    </message>
    <message>
        <source>≥ %1</source>
        <translation>≥ %1</translation>
    </message>
    <message>
        <source>p50 %1 µs, p99.9 %2 µs; %3 late replies (the hold sent instead), %4 periods missed (lost, or held by the link while the check was late); %5 answered of %6 received</source>
        <translation>p50 %1 µs, p99.9 %2 µs; pozdní odpovědi: %3 (místo nich odeslána držená poloha), vynechané periody: %4 (ztracené, nebo pozdržené spojením, když kontrola nestihla odpovědět); přijato: %6, zodpovězeno: %5</translation>
    </message>
    <message>
        <source>periods were missed or replies slow (p99.9 limit %1 µs: %2 % of the period)</source>
        <translation>periody byly vynechány nebo odpovědi pomalé (mez p99.9 %1 µs: %2 % periody)</translation>
    </message>
    <message>
        <source>no period missed; p99.9 below %1 % of the period (%2 µs)</source>
        <translation>žádná perioda nevynechána; p99.9 pod %1 % periody (%2 µs)</translation>
    </message>
    <message>
        <source>%1; measured joints moved at most %2° over %3 s</source>
        <translation>%1; změřené klouby se za %3 s pohnuly nejvýše o %2°</translation>
    </message>
    <message>
        <source>The application entered commanding at %1 s: the check answered with the held position (the interpolator's pose), an overlay of zero.</source>
        <translation>Aplikace přešla do řízení v %1 s: kontrola odpovídala drženou polohou (polohou interpolátoru), s nulovým překryvem.</translation>
    </message>
    <message>
        <source>Monitoring only: the check sent the monitoring reply.</source>
        <translation>Jen sledování: kontrola posílala odpověď pro sledování.</translation>
    </message>
    <message>
        <source>%1 The robot moved more than %2° (its own application moved it): the figures at rest are not judged</source>
        <translation>%1 Robot se pohnul o více než %2° (pohnula jím jeho vlastní aplikace): hodnoty v klidu se neposuzují</translation>
    </message>
    <message>
        <source>%1 The robot stood still</source>
        <translation>%1 Robot stál v klidu</translation>
    </message>
    <message>
        <source>%1 during the run</source>
        <translation>%1 během kontroly</translation>
    </message>
    <message>
        <source>the robot reported a safety stop</source>
        <translation>robot hlásil bezpečnostní zastavení</translation>
    </message>
    <message>
        <source>the controller's messages did not carry the safety state</source>
        <translation>zprávy řídicí jednotky neobsahovaly bezpečnostní stav</translation>
    </message>
    <message>
        <source>normal operation throughout</source>
        <translation>po celou dobu normální provoz</translation>
    </message>
    <message>
        <source>the controller's messages did not carry the operation mode</source>
        <translation>zprávy řídicí jednotky neobsahovaly provozní režim</translation>
    </message>
    <message>
        <source>the operation mode changed during the check</source>
        <translation>provozní režim se během kontroly změnil</translation>
    </message>
    <message>
        <source>T1: the controller limits the speed to 250 mm/s and the enabling switch must be held; the cell's runs are made for AUT</source>
        <translation>T1: řídicí jednotka omezuje rychlost na 250 mm/s a musí se držet povolovací tlačítko; běhy buňky jsou určeny pro AUT</translation>
    </message>
    <message>
        <source>T2: test mode at full speed with the enabling switch held; the cell's runs are made for AUT</source>
        <translation>T2: testovací režim v plné rychlosti s drženým povolovacím tlačítkem; běhy buňky jsou určeny pro AUT</translation>
    </message>
    <message>
        <source>automatic: the cell's runs are made for it</source>
        <translation>automatický: běhy buňky jsou určeny pro něj</translation>
    </message>
    <message>
        <source>the controller's messages did not carry the seven drive states</source>
        <translation>zprávy řídicí jednotky neobsahovaly stavy sedmi pohonů</translation>
    </message>
    <message>
        <source>a drive was not ACTIVE during the check: nothing can move</source>
        <translation>některý pohon nebyl během kontroly ACTIVE: nic se nemůže pohnout</translation>
    </message>
    <message>
        <source>all seven ACTIVE throughout</source>
        <translation>všech sedm po celou dobu ACTIVE</translation>
    </message>
    <message>
        <source>the controller's messages did not carry the control mode</source>
        <translation>zprávy řídicí jednotky neobsahovaly režim řízení</translation>
    </message>
    <message>
        <source>suitable: the admittance commands joint positions, which position control follows stiffly (the thesis's set-up)</source>
        <translation>vhodný: admitance přikazuje polohy kloubů a polohové řízení je tuze sleduje (uspořádání z diplomové práce)</translation>
    </message>
    <message>
        <source>suitable: joint positions through the robot's joint springs (also the mode a torque overlay needs); the springs add their compliance to the admittance's</source>
        <translation>vhodný: polohy kloubů přes kloubové pružiny robota (tento režim potřebuje i překryv momentů); pružiny přidávají svou poddajnost k poddajnosti admitance</translation>
    </message>
    <message>
        <source>not suitable: a Cartesian spring between the commanded joints and the robot changes the admittance's stiffness</source>
        <translation>nevhodný: kartézská pružina mezi přikázanými klouby a robotem mění tuhost admitance</translation>
    </message>
    <message>
        <source>no control mode: the application's motion sets none</source>
        <translation>žádný režim řízení: pohyb aplikace žádný nenastavuje</translation>
    </message>
    <message>
        <source>smallest margin A%1 %2° (limits of %3)</source>
        <translation>nejmenší rezerva A%1 %2° (meze robota %3)</translation>
    </message>
    <message>
        <source>A%1 is within the supervisor's %2° margin (or beyond its limit): the loop would stop at once</source>
        <translation>A%1 je v rezervě dohledu %2° (nebo za svou mezí): smyčka by se ihned zastavila</translation>
    </message>
    <message>
        <source>A%1 is within %2° of its limit: little room for the cleaning's motion</source>
        <translation>A%1 je méně než %2° od své meze: málo místa pro pohyb čištění</translation>
    </message>
    <message>
        <source>every joint at least %1° inside its limits</source>
        <translation>každý kloub alespoň %1° uvnitř svých mezí</translation>
    </message>
    <message>
        <source>mismatch %1 N at the flange (flange frame [%2, %3, %4] N; ≈ %5 kg): measured %6 N, tool file '%7' %8 N</source>
        <translation>rozdíl %1 N na přírubě (v souřadnicích příruby [%2; %3; %4] N; ≈ %5 kg): změřeno %6 N, soubor nástroje „%7“ %8 N</translation>
    </message>
    <message>
        <source>τ_ext not reported</source>
        <translation>τ_ext nehlášen</translation>
    </message>
    <message>
        <source>the controller's messages did not carry the external torques</source>
        <translation>zprávy řídicí jednotky neobsahovaly vnější momenty</translation>
    </message>
    <message>
        <source>not judged: the robot moved during the check</source>
        <translation>neposuzuje se: robot se během kontroly pohnul</translation>
    </message>
    <message>
        <source>above %1 N: the tool file does not describe what is mounted (the cleaning presses 10 N)</source>
        <translation>více než %1 N: soubor nástroje nepopisuje, co je namontováno (čištění přitlačuje 10 N)</translation>
    </message>
    <message>
        <source>within %1 N of the tool file's weight</source>
        <translation>do %1 N od tíhy podle souboru nástroje</translation>
    </message>
    <message>
        <source>ACTIVE</source>
        <translation>AKTIVNÍ</translation>
    </message>
    <message>
        <source>released</source>
        <translation>uvolněno</translation>
    </message>
    <message>
        <source>smartPAD %1, external A %2, external B %3, partner %4</source>
        <translation>smartPAD %1, externí A %2, externí B %3, partner %4</translation>
    </message>
    <message>
        <source>the controller's FRI I/O did not carry the four EStop.* circuits</source>
        <translation>FRI I/O řídicí jednotky neobsahovalo čtyři obvody EStop.*</translation>
    </message>
    <message>
        <source>an e-stop was active during the check:%1</source>
        <translation>během kontroly bylo aktivní nouzové zastavení:%1</translation>
    </message>
    <message>
        <source>all four circuits released throughout</source>
        <translation>všechny čtyři obvody po celou dobu uvolněny</translation>
    </message>
    <message>
        <source>%1 of %2 terminals set (%3); brush output %4</source>
        <translation>nastaveno %1 z %2 svorek (%3); výstup kartáče %4</translation>
    </message>
    <message>
        <source>none</source>
        <translation>žádné</translation>
    </message>
    <message>
        <source>ON</source>
        <translation>ZAP.</translation>
    </message>
    <message>
        <source>off</source>
        <translation>vyp.</translation>
    </message>
    <message>
        <source>the controller's FRI I/O did not carry IOBox.Terminals</source>
        <translation>FRI I/O řídicí jednotky neobsahovalo IOBox.Terminals</translation>
    </message>
    <message>
        <source>in %1 states the terminals contradicted the e-stop circuits (%2)</source>
        <translation>svorky odporovaly obvodům nouzového zastavení (počet stavů: %1; %2)</translation>
    </message>
    <message>
        <source>the brush motor's output was on while nothing was commanded</source>
        <translation>výstup motoru kartáče byl zapnutý, ačkoli nic nebylo přikázáno</translation>
    </message>
    <message>
        <source>the e-stop terminals agree with the circuits; the brush output is off</source>
        <translation>svorky nouzového zastavení souhlasí s obvody; výstup kartáče je vypnutý</translation>
    </message>
    <message>
        <source>no timestamps</source>
        <translation>žádná časová razítka</translation>
    </message>
    <message>
        <source>the controller's messages carried no (or too few) timestamps</source>
        <translation>zprávy řídicí jednotky neobsahovaly žádná (nebo příliš málo) časových razítek</translation>
    </message>
    <message>
        <source>spacing %1–%2 ms (p99 %3 ms) against %4 ms; from the cycles p99 %5 ms, max %6 ms; drift %7 ppm against this PC; offset %8 s</source>
        <translation>rozestup %1–%2 ms (p99 %3 ms) proti %4 ms; odchylka od cyklů p99 %5 ms, max. %6 ms; drift %7 ppm proti tomuto PC; posun %8 s</translation>
    </message>
    <message>
        <source>%1; %2</source>
        <translation>%1; %2</translation>
    </message>
    <message>
        <source>%1 stamps stood or ran back</source>
        <translation>razítka stála nebo běžela zpět (počet: %1)</translation>
    </message>
    <message>
        <source>p99 off the cycles above %1 % of the period</source>
        <translation>odchylka p99 od cyklů nad %1 % periody</translation>
    </message>
    <message>
        <source>worst off the cycles above %1 % of the period</source>
        <translation>největší odchylka od cyklů nad %1 % periody</translation>
    </message>
    <message>
        <source>drift beyond ±%1 ppm</source>
        <translation>drift mimo ±%1 ppm</translation>
    </message>
    <message>
        <source>irregular: %1. The loop's time runs on the controller's cycles (its sequence counter), not on these stamps, but records that use them will be irregular too</source>
        <translation>nepravidelné: %1. Čas smyčky se řídí cykly řídicí jednotky (jejím pořadovým čítačem), ne těmito razítky, ale záznamy, které je používají, budou nepravidelné také</translation>
    </message>
    <message>
        <source>regular: p99 within %1 % and worst within %2 % of the period, drift within ±%3 ppm</source>
        <translation>pravidelné: p99 do %1 % a nejhorší do %2 % periody, drift do ±%3 ppm</translation>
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
        <translation>%1: musí být v rozmezí %2–%3 %4</translation>
    </message>
    <message>
        <source>force_limit_n: must be above force_n</source>
        <translation>force_limit_n: musí být větší než force_n</translation>
    </message>
    <message>
        <source>normal_stiffness_n_per_m: force_n / normal_stiffness_n_per_m must reach 3 cm beyond the standoff</source>
        <translation>normal_stiffness_n_per_m: force_n / normal_stiffness_n_per_m musí sahat 3 cm za odstup od povrchu</translation>
    </message>
    <message>
        <source>heel back</source>
        <translation>pata zezadu</translation>
    </message>
    <message>
        <source>side +y, behind</source>
        <translation>bok +y, vzadu</translation>
    </message>
    <message>
        <source>side +y, in front</source>
        <translation>bok +y, vpředu</translation>
    </message>
    <message>
        <source>top</source>
        <translation>shora</translation>
    </message>
    <message>
        <source>toe front</source>
        <translation>špička zepředu</translation>
    </message>
    <message>
        <source>side -y</source>
        <translation>bok -y</translation>
    </message>
    <message>
        <source>cleaning settings: %1</source>
        <translation>nastavení čištění není platné: %1</translation>
    </message>
    <message>
        <source>the shoe has no surface with regions to plan on</source>
        <translation>bota nemá povrch s oblastmi, na kterém by šlo plánovat</translation>
    </message>
    <message>
        <source>the robot is not of the iiwa's structure: no analytic IK</source>
        <translation>robot nemá strukturu iiwa: chybí analytická IK</translation>
    </message>
    <message>
        <source>the shoe has no upper above its sole</source>
        <translation>bota nemá nad podešví žádný svršek</translation>
    </message>
    <message>
        <source>across x=%1 mm</source>
        <translation>napříč x = %1 mm</translation>
    </message>
    <message>
        <source>toe front y=%1 mm</source>
        <translation>špička zepředu y = %1 mm</translation>
    </message>
    <message>
        <source>heel back y=%1 mm</source>
        <translation>pata zezadu y = %1 mm</translation>
    </message>
    <message>
        <source>no configuration reaches it</source>
        <translation>žádná konfigurace ramene na něj nedosáhne</translation>
    </message>
    <message>
        <source>a joint would come within %1° of its limit</source>
        <translation>kloub by se přiblížil ke své mezi na méně než %1°</translation>
    </message>
    <message>
        <source>the arm or the tool's body comes closer to the shoe than %1 mm</source>
        <translation>rameno nebo tělo nástroje se přiblíží k botě na méně než %1 mm</translation>
    </message>
    <message>
        <source>the arm would change its configuration inside the stroke</source>
        <translation>rameno by uprostřed tahu změnilo konfiguraci</translation>
    </message>
    <message>
        <source>touch '%1': the shoe has no surface there</source>
        <translation>dotyk „%1“: bota tam nemá žádný povrch</translation>
    </message>
    <message>
        <source>touch '%1': %2</source>
        <translation>dotyk „%1“: %2</translation>
    </message>
    <message>
        <source>stroke '%1': %2</source>
        <translation>tah „%1“: %2</translation>
    </message>
    <message>
        <source>%1, first half</source>
        <translation>%1, první polovina</translation>
    </message>
    <message>
        <source>%1, second half</source>
        <translation>%1, druhá polovina</translation>
    </message>
    <message>
        <source>no stroke reaches the shoe's upper</source>
        <translation>žádný tah nedosáhne na svršek boty</translation>
    </message>
    <message>
        <source>'touch %1'</source>
        <translation>dotyk „%1“</translation>
    </message>
    <message>
        <source>stroke '%1'</source>
        <translation>tah „%1“</translation>
    </message>
    <message>
        <source>%1: no clear way to it from the touch before</source>
        <translation>%1: od předchozího dotyku k němu nevede volná cesta</translation>
    </message>
    <message>
        <source>%1: no clear way to it from the stroke before</source>
        <translation>%1: od předchozího tahu k němu nevede volná cesta</translation>
    </message>
    <message>
        <source>%1: no clear way up from its start</source>
        <translation>%1: z jeho začátku nevede volná cesta nahoru</translation>
    </message>
    <message>
        <source>%1: no clear way down to it from above</source>
        <translation>%1: shora k němu nevede volná cesta dolů</translation>
    </message>
    <message>
        <source>the plan has no shoe to plan again</source>
        <translation>plán nemá botu, pro kterou by šel naplánovat znovu</translation>
    </message>
    <message>
        <source>the shoe has no surface to brush</source>
        <translation>bota nemá povrch ke kartáčování</translation>
    </message>
    <message>
        <source>the plan cannot be made: %1</source>
        <translation>plán nelze sestavit: %1</translation>
    </message>
</context>
<context>
    <name>experiment</name>
    <message>
        <source>step_rad: %1 rad on A%2 is above v_max·T = %3 rad at a period of %4 ms (%5 rad/s)</source>
        <translation>step_rad: %1 rad na A%2 je víc než v_max·T = %3 rad při periodě %4 ms (%5 rad/s)</translation>
    </message>
</context>
<context>
    <name>ik</name>
    <message>
        <source>joint %1 outside its limits</source>
        <translation>kloub %1 mimo své meze</translation>
    </message>
    <message>
        <source>shoulder singularity (joints 1 and 3 aligned, or W on the base axis)</source>
        <translation>singularita ramene (klouby 1 a 3 v zákrytu nebo W na ose základny)</translation>
    </message>
    <message>
        <source>elbow singularity (arm stretched)</source>
        <translation>singularita lokte (natažená paže)</translation>
    </message>
    <message>
        <source>wrist singularity (joints 5 and 7 aligned)</source>
        <translation>singularita zápěstí (klouby 5 a 7 v zákrytu)</translation>
    </message>
    <message>
        <source>unreachable: the wrist point is out of the arm's reach</source>
        <translation>nedosažitelné: bod zápěstí je mimo dosah paže</translation>
    </message>
    <message>
        <source>invalid pose: NaN/Inf, or the rotation is not orthonormal</source>
        <translation>neplatná poloha: NaN/Inf nebo rotace není ortonormální</translation>
    </message>
    <message>
        <source>the robot description is not of the iiwa's structure</source>
        <translation>popis robota nemá strukturu iiwa</translation>
    </message>
    <message>
        <source>unknown</source>
        <translation>neznámé</translation>
    </message>
</context>
<context>
    <name>line</name>
    <message>
        <source>the target pose is not finite</source>
        <translation>cílová poloha není konečná</translation>
    </message>
    <message>
        <source>the robot is not of the iiwa's structure: no analytic IK</source>
        <translation>robot nemá strukturu iiwa: chybí analytická IK</translation>
    </message>
    <message>
        <source>the elbow angle is undefined at the start (arm stretched or wrist on the base axis)</source>
        <translation>úhel lokte je na začátku neurčený (natažená paže nebo zápěstí na ose základny)</translation>
    </message>
    <message>
        <source>the target elbow angle is not finite</source>
        <translation>cílový úhel lokte není konečný</translation>
    </message>
    <message>
        <source>the line leaves the reachable space at %1 % of its length: configuration changes</source>
        <translation>přímka opouští dosažitelný prostor v %1 % své délky: mění se konfigurace</translation>
    </message>
    <message>
        <source>the line leaves the reachable space at %1 % of its length: %2</source>
        <translation>přímka opouští dosažitelný prostor v %1 % své délky: %2</translation>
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
        <translation>na port %1 nic nepřišlo</translation>
    </message>
    <message>
        <source>FRI: no monitoring message for %1 periods (link lost)</source>
        <translation>FRI: žádná monitorovací zpráva (počet period: %1, spojení ztraceno)</translation>
    </message>
    <message>
        <source>FRI: no monitoring message for %1 periods (link lost); since the last one: %2</source>
        <translation>FRI: žádná monitorovací zpráva (počet period: %1, spojení ztraceno); od poslední: %2</translation>
    </message>
    <message>
        <source>FRI: no monitoring message within %1 s</source>
        <translation>FRI: do %1 s nepřišla žádná monitorovací zpráva</translation>
    </message>
    <message>
        <source>FRI: no monitoring message within %1 s: %2</source>
        <translation>FRI: do %1 s nepřišla žádná monitorovací zpráva: %2</translation>
    </message>
    <message>
        <source>FRI: receive failed</source>
        <translation>FRI: příjem selhal</translation>
    </message>
    <message>
        <source>FRI: the controller ended the session (IDLE)</source>
        <translation>FRI: řídicí jednotka ukončila relaci (IDLE)</translation>
    </message>
    <message>
        <source>FRI: link stopped</source>
        <translation>FRI: spojení zastaveno</translation>
    </message>
    <message>
        <source>the robot's FRI period is %1 ms, the loop's %2 ms</source>
        <translation>perioda FRI robota je %1 ms, perioda smyčky %2 ms</translation>
    </message>
    <message>
        <source>the robot's FRI period is %1 ms, at which the controller settings are not valid: %2</source>
        <translation>perioda FRI robota je %1 ms a nastavení regulátoru při ní není platné: %2</translation>
    </message>
    <message>
        <source>socket: %1</source>
        <translation>socket: %1</translation>
    </message>
    <message>
        <source>cannot bind %1: %2</source>
        <translation>nelze obsadit %1: %2</translation>
    </message>
    <message>
        <source>expected auto, 1.14, 1.15, 1.16 or 2.7, got '%1'</source>
        <translation>očekáváno auto, 1.14, 1.15, 1.16 nebo 2.7, zadáno „%1“</translation>
    </message>
    <message>
        <source>1 datagram from %1</source>
        <translation>1 datagram z %1</translation>
    </message>
    <message>
        <source>%1 datagrams from %2</source>
        <translation>datagramy z %2: %1</translation>
    </message>
    <message>
        <source>%1 (and other ports)</source>
        <translation>%1 (i z dalších portů)</translation>
    </message>
    <message>
        <source>FRI 1.15 or 2.7</source>
        <translation>FRI 1.15 nebo 2.7</translation>
    </message>
    <message>
        <source>none an %1 monitoring message</source>
        <translation>žádný není monitorovací zprávou %1</translation>
    </message>
    <message>
        <source>%1 not an %2 monitoring message</source>
        <translation>%1 z nich není monitorovací zprávou %2</translation>
    </message>
    <message>
        <source>all decodable as both 1.15 and 2.7 (none taken)</source>
        <translation>všechny čitelné jako 1.15 i 2.7 (žádný nepřijat)</translation>
    </message>
    <message>
        <source>%1 decodable as both 1.15 and 2.7 (not taken)</source>
        <translation>%1 z nich čitelných jako 1.15 i 2.7 (nepřijaty)</translation>
    </message>
    <message>
        <source>all without connectionInfo</source>
        <translation>všechny bez connectionInfo</translation>
    </message>
    <message>
        <source>%1 without connectionInfo</source>
        <translation>%1 z nich bez connectionInfo</translation>
    </message>
    <message>
        <source>all IDLE (the controller's FRI session has not started)</source>
        <translation>všechny IDLE (relace FRI řídicí jednotky nezačala)</translation>
    </message>
    <message>
        <source>%1 IDLE before a session</source>
        <translation>%1 z nich IDLE před relací</translation>
    </message>
    <message>
        <source>they look like FRI 2.7 (length + CRC-32 framing)</source>
        <translation>vypadají jako FRI 2.7 (rámec s délkou a CRC-32)</translation>
    </message>
    <message>
        <source>%1 of them look like FRI 2.7 (length + CRC-32 framing)</source>
        <translation>%1 z nich vypadá jako FRI 2.7 (rámec s délkou a CRC-32)</translation>
    </message>
    <message>
        <source>they decode as FRI 1.15 (bare protobuf, no framing)</source>
        <translation>dekódují se jako FRI 1.15 (čistý protobuf bez rámce)</translation>
    </message>
    <message>
        <source>%1 of them decode as FRI 1.15 (bare protobuf, no framing)</source>
        <translation>%1 z nich se dekóduje jako FRI 1.15 (čistý protobuf bez rámce)</translation>
    </message>
    <message>
        <source>%1: try --fri %2 or --fri auto</source>
        <translation>%1: zkuste --fri %2 nebo --fri auto</translation>
    </message>
    <message>
        <source>%1 refused: not the session's controller %2</source>
        <translation>%1 — odmítnuto, nepochází od řídicí jednotky relace %2</translation>
    </message>
    <message>
        <source>%1 refused: not the controller %2</source>
        <translation>%1 — odmítnuto, nepochází od řídicí jednotky %2</translation>
    </message>
    <message>
        <source>expected HOST[:PORT] with a port in 1–65535, got '%1'</source>
        <translation>očekáváno HOST[:PORT] s portem 1–65535, zadáno „%1“</translation>
    </message>
    <message>
        <source>expected HOST[:PORT], got '%1'</source>
        <translation>očekáváno HOST[:PORT], zadáno „%1“</translation>
    </message>
    <message>
        <source>cannot resolve host '%1' to an IPv4 address</source>
        <translation>název počítače „%1“ nelze přeložit na adresu IPv4</translation>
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
        <translation>skok: A%1 není číslo</translation>
    </message>
    <message>
        <source>step: A%1 beyond its joint limit</source>
        <translation>skok: A%1 za mezí kloubu</translation>
    </message>
    <message>
        <source>step: A%1 would travel %2 rad in one cycle, above v_max·T = %3 rad (%4 rad/s × %5 s)</source>
        <translation>skok: A%1 by za jeden cyklus urazil %2 rad, více než v_max·T = %3 rad (%4 rad/s × %5 s)</translation>
    </message>
    <message>
        <source>stopped: acknowledge first</source>
        <translation>zastaveno: nejprve potvrďte</translation>
    </message>
    <message>
        <source>path: A%1 starts away from the present reference: move to its start first</source>
        <translation>dráha: A%1 nezačíná u nynější reference: nejprve přejeďte na její začátek</translation>
    </message>
</context>
<context>
    <name>main</name>
    <message>
        <source>Capek Console cannot start</source>
        <translation>Capek Console nelze spustit</translation>
    </message>
    <message>
        <source>The start options are listed by capek-console --help.</source>
        <translation>Volby spuštění vypíše capek-console --help.</translation>
    </message>
    <message>
        <source>expected a number in [%1, %2], got '%3'</source>
        <translation>očekáváno číslo v rozsahu [%1, %2], zadáno „%3“</translation>
    </message>
    <message>
        <source>unexpected argument (see --help)</source>
        <translation>nečekaný argument (viz --help)</translation>
    </message>
    <message>
        <source>embedded simulated cell</source>
        <translation>vestavěná simulovaná buňka</translation>
    </message>
    <message>
        <source>only with --robot</source>
        <translation>jen s --robot</translation>
    </message>
    <message>
        <source>expected HOST[:PORT] with a port in 1…65535, got '%1'</source>
        <translation>očekáváno HOST[:PORT] s portem 1…65535, zadáno „%1“</translation>
    </message>
    <message>
        <source>robot %1 over FRI %2</source>
        <translation>robot %1 přes FRI %2</translation>
    </message>
    <message>
        <source>robot %1 over FRI</source>
        <translation>robot %1 přes FRI</translation>
    </message>
    <message>
        <source>expected en or cs, got '%1'</source>
        <translation>očekáváno en nebo cs, zadáno „%1“</translation>
    </message>
    <message>
        <source>expected one of %1, got '%2'</source>
        <translation>očekáváno jedno z %1, zadáno „%2“</translation>
    </message>
</context>
<context>
    <name>recorder</name>
    <message>
        <source>no output stream</source>
        <translation>chybí výstupní proud</translation>
    </message>
    <message>
        <source>cannot create</source>
        <translation>nelze vytvořit</translation>
    </message>
    <message>
        <source>write after close</source>
        <translation>zápis po zavření</translation>
    </message>
    <message>
        <source>write failed</source>
        <translation>zápis selhal</translation>
    </message>
    <message>
        <source>flush failed</source>
        <translation>vyprázdnění vyrovnávací paměti selhalo</translation>
    </message>
    <message>
        <source>close failed</source>
        <translation>zavření selhalo</translation>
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
        <translation>už se nahrává do '%1'</translation>
    </message>
    <message>
        <source>cannot create directory '%1': %2</source>
        <translation>nelze vytvořit složku '%1': %2</translation>
    </message>
    <message>
        <source>cannot create '%1': %2</source>
        <translation>nelze vytvořit '%1': %2</translation>
    </message>
    <message>
        <source>cannot start the recorder thread: %1</source>
        <translation>nelze spustit vlákno záznamu: %1</translation>
    </message>
    <message>
        <source>cannot write '%1': %2</source>
        <translation>nelze zapsat '%1': %2</translation>
    </message>
    <message>
        <source>cannot sync '%1': %2</source>
        <translation>nelze synchronizovat '%1' na disk: %2</translation>
    </message>
    <message>
        <source>cannot close '%1': %2</source>
        <translation>nelze zavřít '%1': %2</translation>
    </message>
</context>
<context>
    <name>settings</name>
    <message>
        <source>must lie in [%1, %2], got %3</source>
        <translation>musí být v rozsahu %1 až %2, zadáno %3</translation>
    </message>
    <message>
        <source>expected thesis or robust, got '%1'</source>
        <translation>očekáváno thesis nebo robust, zadáno „%1“</translation>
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
        <translation>bota nalezena %1, %2, %3 mm a %4° od očekávané polohy (proložení %5 mm RMS)</translation>
    </message>
    <message>
        <source>%1, where it cannot be brushed: %2</source>
        <translation>%1, kde ji nelze vykartáčovat: %2</translation>
    </message>
    <message>
        <source>its strokes differ from the plan's</source>
        <translation>její tahy se liší od tahů plánu</translation>
    </message>
    <message>
        <source>only %1 touches found the shoe (4 are needed)</source>
        <translation>počet dotyků, které botu našly: jen %1 (potřeba jsou 4)</translation>
    </message>
    <message>
        <source>touch %1 is %2 mm from the shoe's surface as fitted (more than %3 mm): the shoe is not the one described, or something else was touched</source>
        <translation>dotyk %1 je %2 mm od proloženého povrchu boty (víc než %3 mm): bota není ta popsaná, nebo se dotyk trefil do něčeho jiného</translation>
    </message>
    <message>
        <source>must not be empty</source>
        <translation>nesmí být prázdné</translation>
    </message>
    <message>
        <source>has both primitives and mesh: give one of them</source>
        <translation>má primitiva i síť: uveďte jen jedno z nich</translation>
    </message>
    <message>
        <source>needs primitives (boxes and ellipsoids) or a mesh (a scan's file)</source>
        <translation>potřebuje primitiva (kvádry a elipsoidy) nebo síť (soubor skenu)</translation>
    </message>
    <message>
        <source>the shoe must stand within the arm's reach (|xy| ≤ 0.85 m, 0 ≤ z ≤ 1.2 m)</source>
        <translation>bota musí stát v dosahu paže (|xy| ≤ 0,85 m, 0 ≤ z ≤ 1,2 m)</translation>
    </message>
    <message>
        <source>must be letters, digits, _ or - (the cell's geom is shoe_&lt;name&gt;), got '%1'</source>
        <translation>smí obsahovat jen písmena, číslice, _ nebo - (geometrie buňky je shoe_&lt;název&gt;), zadáno „%1“</translation>
    </message>
    <message>
        <source>expected box or ellipsoid, got '%1'</source>
        <translation>očekáváno box nebo ellipsoid, zadáno „%1“</translation>
    </message>
    <message>
        <source>must be positive, got %1</source>
        <translation>musí být kladné, zadáno %1</translation>
    </message>
    <message>
        <source>must be at most %1 m (metres, not millimetres), got %2</source>
        <translation>musí být nejvýše %1 m (v metrech, ne v milimetrech), zadáno %2</translation>
    </message>
    <message>
        <source>must lie within %1 m of the shoe's origin (metres, not millimetres)</source>
        <translation>musí ležet nejvýše %1 m od počátku boty (v metrech, ne v milimetrech)</translation>
    </message>
    <message>
        <source>unknown region '%1' (expected sole, toe, vamp, quarters or heel)</source>
        <translation>neznámá oblast „%1“ (očekáváno sole, toe, vamp, quarters nebo heel)</translation>
    </message>
    <message>
        <source>expected a list of at least one primitive</source>
        <translation>očekáván seznam s alespoň jedním primitivem</translation>
    </message>
    <message>
        <source>duplicate primitive name '%1' (also %2)</source>
        <translation>opakovaný název primitiva „%1“ (také %2)</translation>
    </message>
    <message>
        <source>leave nothing but the sole to brush: no visible primitive outside the sole region</source>
        <translation>k čištění by zbyla jen podrážka: mimo oblast podrážky není žádné viditelné primitivum</translation>
    </message>
</context>
<context>
    <name>tool</name>
    <message>
        <source>must lie within %1 m of the flange (metres, not millimetres)</source>
        <translation>musí ležet nejvýše %1 m od příruby (v metrech, ne v milimetrech)</translation>
    </message>
    <message>
        <source>must not be empty</source>
        <translation>nesmí být prázdné</translation>
    </message>
    <message>
        <source>must be positive, got %1</source>
        <translation>musí být kladné, zadáno %1</translation>
    </message>
    <message>
        <source>must be within ±360°</source>
        <translation>musí být v rozsahu ±360°</translation>
    </message>
    <message>
        <source>must be positive and at most 0.5 m, got %1</source>
        <translation>musí být kladné a nejvýše 0,5 m, zadáno %1</translation>
    </message>
    <message>
        <source>expected a list of parts (empty for no tool)</source>
        <translation>očekáván seznam částí (bez nástroje prázdný)</translation>
    </message>
    <message>
        <source>at most %1 parts, got %2</source>
        <translation>počet částí: nejvýše %1, zadáno %2</translation>
    </message>
    <message>
        <source>duplicate part name '%1' (also %2)</source>
        <translation>opakovaný název části „%1“ (také %2)</translation>
    </message>
    <message>
        <source>total mass %1 kg exceeds the iiwa 7's payload of %2 kg</source>
        <translation>celková hmotnost %1 kg překračuje nosnost iiwa 7 (%2 kg)</translation>
    </message>
</context>
<context>
    <name>yaml</name>
    <message>
        <source>cannot open the file</source>
        <translation>soubor nelze otevřít</translation>
    </message>
    <message>
        <source>must be %1 (signals in order)</source>
        <translation>musí být %1 (signály v pořadí)</translation>
    </message>
    <message>
        <source>unknown role '%1' (none, estop_external_a, estop_external_b, estop_partner, brush_output)</source>
        <translation>neznámá role „%1“ (none, estop_external_a, estop_external_b, estop_partner, brush_output)</translation>
    </message>
    <message>
        <source>expected true or false</source>
        <translation>očekáváno true nebo false</translation>
    </message>
    <message>
        <source>expected a map of named poses</source>
        <translation>očekávána mapa pojmenovaných poloh</translation>
    </message>
    <message>
        <source>must be greater than position_min_deg</source>
        <translation>musí být větší než position_min_deg</translation>
    </message>
    <message>
        <source>must lie within ±360°</source>
        <translation>musí ležet v rozsahu ±360°</translation>
    </message>
    <message>
        <source>must be positive</source>
        <translation>musí být kladné</translation>
    </message>
    <message>
        <source>not a physical inertia (must be positive definite, principal moments obeying the triangle inequality)</source>
        <translation>nefyzikální setrvačnost (musí být pozitivně definitní a hlavní momenty musí splňovat trojúhelníkovou nerovnost)</translation>
    </message>
    <message>
        <source>YAML syntax error: %1</source>
        <translation>chyba syntaxe YAML: %1</translation>
    </message>
    <message>
        <source>expected a map of keys</source>
        <translation>očekávána mapa klíčů</translation>
    </message>
    <message>
        <source>unknown key (expected one of: %1)</source>
        <translation>neznámý klíč (očekáván jeden z: %1)</translation>
    </message>
    <message>
        <source>missing required key</source>
        <translation>chybí povinný klíč</translation>
    </message>
    <message>
        <source>expected a list</source>
        <translation>očekáván seznam</translation>
    </message>
    <message>
        <source>expected exactly %1 entries, got %2</source>
        <translation>počet položek má být přesně %1, zadáno %2</translation>
    </message>
    <message>
        <source>expected a number</source>
        <translation>očekáváno číslo</translation>
    </message>
    <message>
        <source>expected a number, got '%1'</source>
        <translation>očekáváno číslo, zadáno „%1“</translation>
    </message>
    <message>
        <source>must be a finite number, got '%1'</source>
        <translation>musí být konečné číslo, zadáno „%1“</translation>
    </message>
    <message>
        <source>expected a string</source>
        <translation>očekáván text</translation>
    </message>
</context>
</TS>