"""Czech texts of issue 16 ("say it plainly, in both languages"): the stop causes in words, the
cleaning strokes, the thesis procedures and their parameters, the panels' tooltips.
Merged by fill_translations.py."""

CS = {
    # The supervisor's causes, worded by the console (widgets/cause_texts.cpp)
    'software stop pressed on the console': 'na konzoli stisknuto softwarové zastavení',
    'external e-stop channels A and B open': 'externí nouzové zastavení: rozpojeny kanály A i B',
    'external channel A open': 'externí kanál A rozpojen',
    'external channel B open': 'externí kanál B rozpojen',
    "partner robot's e-stop pressed, or the jumper plug removed":
        'stisknuto nouzové zastavení partnerského robota, nebo vytažena propojka',
    'robot controller in %1': 'řídicí jednotka robota: %1',
    'drives not all on (%1 %2)': 'pohony nejsou všechny zapnuté (%1 %2)',
    'link to the robot lost: no state since the session ended':
        'spojení s robotem ztraceno: od konce relace nepřišel žádný stav',
    'invalid measurement %1': 'neplatné měření %1',
    'the controller computed an invalid command %1': 'regulátor vypočítal neplatný povel %1',
    'control period %1 s is not valid': 'perioda řízení %1 s není platná',
    'command step of %1 is %2, more than its velocity limit allows (%3)':
        'krok povelu kloubu %1 je %2, víc, než dovoluje jeho mez rychlosti (%3)',
    '%1 commanded to %2, outside its range %3 to %4': '%1 má povel na %2, mimo svůj rozsah %3 až %4',
    '%1 at %2, within %3 of its limit %4': '%1 je na %2, blíž než %3 ke své mezi %4',
    'torque %1 N m over the limit %2 N m': 'moment %1 N m nad mezí %2 N m',
    'force %1 N over the limit %2 N': 'síla %1 N nad mezí %2 N',
    'FRI link quality %1 while %2; good or better is needed':
        'kvalita spojení FRI %1 ve stavu %2; je potřeba alespoň dobrá',
    # The stop banner and the safety panel
    'No cause remains: Acknowledge lets motion resume': 'Žádná příčina nezbývá: po potvrzení se lze znovu pohybovat',
    'Present now: %1': 'Nyní trvá: %1',
    "the simulated cabinet's stop, which Acknowledge resets first":
        'zastavení simulovaného rozvaděče, které potvrzení nejdřív zruší',
    'Latched at %1 s: %2': 'Zablokováno v %1 s: %2',
    'Latched: %1': 'Zablokováno: %1',
    'Stop causes now': 'Příčiny zastavení nyní',
    "The stop's first cause, kept until Acknowledge": 'První příčina zastavení, drží se až do potvrzení',
    'What still stops the arm: Acknowledge succeeds once this is none':
        'Co rameno stále zastavuje: potvrzení projde, až tu nebude nic',
    "As if the smartPAD's emergency stop were pressed": 'Jako by bylo stisknuto nouzové zastavení smartPADu',
    "As if the external e-stop's first circuit were open":
        'Jako by byl rozpojen první okruh externího nouzového zastavení',
    "As if the external e-stop's second circuit were open":
        'Jako by byl rozpojen druhý okruh externího nouzového zastavení',
    "As if the partner robot's emergency stop were pressed":
        'Jako by bylo stisknuto nouzové zastavení partnerského robota',
    'Without the plug and without the cross-link the partner circuit is open':
        'Bez propojky a bez vzájemného propojení robotů je okruh partnera rozpojen',
    "The I/O box's signals as the robot reports them, live": 'Signály I/O boxu, jak je robot právě hlásí',

    # Cleaning strokes and touches, by the core's names (Texts::stroke)
    'across x = %1 mm': 'napříč x = %1 mm',
    'toe front y = %1 mm': 'špička zepředu y = %1 mm',
    'heel back y = %1 mm': 'pata zezadu y = %1 mm',
    '%1, first half': '%1, první polovina',
    '%1, second half': '%1, druhá polovina',
    'touch: heel back': 'dotyk: pata zezadu',
    'touch: side +y, behind': 'dotyk: bok +y, vzadu',
    'touch: side +y, in front': 'dotyk: bok +y, vpředu',
    'touch: top': 'dotyk: shora',
    'touch: toe front': 'dotyk: špička zepředu',
    'touch: side -y': 'dotyk: bok -y',

    # The thesis procedures (widgets/experiment_texts.cpp)
    'Jacobian check': 'Ověření jakobiánu',
    'Torque model error': 'Chyba modelu momentů',
    'Joint step response': 'Odezva kloubu na skok',
    'Simulated force': 'Simulovaná síla',
    'Real force': 'Skutečná síla',
    'Brush noise': 'Šum kartáče',
    'Thesis 9.1: deflections x_d in steps along each axis through J⁺; the error of the measured deflection against |x_d|.':
        'Práce 9.1: výchylky x_d po krocích podél každé osy přes J⁺; chyba změřené výchylky vůči |x_d|.',
    'Thesis 9.2: trajectory T1 without a tool; τ_ext of each joint at rest and in motion, and its spectral peaks.':
        'Práce 9.2: trajektorie T1 bez nástroje; τ_ext každého kloubu v klidu a v pohybu a jeho spektrální špičky.',
    'Thesis 9.3: a 0.017 rad step of one joint at P1 and P2; rise and settling time, overshoot, oscillation, model order.':
        'Práce 9.3: skok 0,017 rad jednoho kloubu v P1 a P2; doba náběhu a ustálení, překmit, kmitání, řád modelu.',
    'Thesis 9.4: ±F simulated along each axis at P3, K = 1000 and 500 (halved gains), both modes; 63 % time constants.':
        'Práce 9.4: ±F simulovaná podél každé osy v P3, K = 1000 a 500 (poloviční zesílení), oba režimy; časové konstanty 63 %.',
    'Thesis 9.5: pushes on the flange along each axis, both ways (scripted on the simulated cell); the deflection following the wrench.':
        'Práce 9.5: tlaky na přírubu podél každé osy, oběma směry (na simulované buňce podle skriptu); výchylka sledující sílu a moment.',
    'Thesis 9.6: the brush motor on and off at P5; noise frequency, mean and deviation per axis, offset shift; then contact with the shoe.':
        'Práce 9.6: motor kartáče zapnutý a vypnutý v P5; frekvence šumu, průměr a odchylka v každé ose, posun nulové úrovně; pak kontakt s botou.',
    # Their parameters: names
    'Axes': 'Osy',
    'Deflections [m]': 'Výchylky [m]',
    'Controller mode': 'Režim regulátoru',
    'Stiffness K [N/m]': 'Tuhost K [N/m]',
    'Each level [s]': 'Každá úroveň [s]',
    'Averaged [s]': 'Průměrováno [s]',
    'Poses': 'Polohy',
    'Joint': 'Kloub',
    'Step [rad]': 'Skok [rad]',
    'Before the step [s]': 'Před skokem [s]',
    'After the step [s]': 'Po skoku [s]',
    'Highest model order': 'Nejvyšší řád modelu',
    'Push [N]': 'Tlak [N]',
    'Rise and fall [s]': 'Náběh a doběh [s]',
    'Push held [s]': 'Držení tlaku [s]',
    'Between pushes [s]': 'Mezi tlaky [s]',
    'Cases': 'Případy',
    'Before the first step [s]': 'Před prvním skokem [s]',
    'Rests [rad]': 'Zastávky [rad]',
    'Speed (fraction of v_max)': 'Rychlost (podíl v_max)',
    'Each rest [s]': 'Každá zastávka [s]',
    'Settling left out [s]': 'Vynechané ustalování [s]',
    'Spectral peaks': 'Spektrální špičky',
    'Motor on at [s]': 'Zapnutí motoru v [s]',
    'Motor off at [s]': 'Vypnutí motoru v [s]',
    'Recorded after off [s]': 'Záznam po vypnutí [s]',
    'Spin-up left out [s]': 'Vynechaný rozběh [s]',
    'Contact pose [rad]': 'Poloha kontaktu [rad]',
    'On the shoe [s]': 'Na botě [s]',
    # … and what they mean (the fields' tooltips)
    'K of the translations (K_p scaled by K/1000)': 'K pro posuny (K_p škálováno poměrem K/1000)',
    'the axes, in turn': 'osy, postupně',
    'the steps of x_d along each axis [m]': 'kroky x_d podél každé osy [m]',
    'the controller mode': 'režim regulátoru',
    'K of the translations': 'K pro posuny',
    'each level [s]': 'každá úroveň [s]',
    'the last part of each level, averaged [s]': 'poslední část každé úrovně, zprůměrovaná [s]',
    'the poses, in turn': 'polohy, postupně',
    'the stepped joint, 1–7': 'kloub, který skočí, 1–7',
    "the step: at most one period's travel at v_max": 'skok: nejvýš dráha jedné periody při v_max',
    'holding before the step [s]': 'držení před skokem [s]',
    'recorded after the step [s]': 'záznam po skoku [s]',
    'the highest model order tried': 'nejvyšší zkoušený řád modelu',
    "the scripted push's force [N]": 'síla tlaku podle skriptu [N]',
    "the push's rise and fall [s]": 'náběh a doběh tlaku [s]',
    'the push held [s]': 'doba držení tlaku [s]',
    'released, between pushes [s]': 'uvolněno, mezi tlaky [s]',
    "mode-K: translational stiffness K [N/m]; the thesis mode's K_p scaled by K/1000":
        'režim-K: translační tuhost K [N/m]; K_p režimu thesis škálováno poměrem K/1000',
    'the simulated force [N]': 'simulovaná síla [N]',
    'before the first step [s]': 'před prvním skokem [s]',
    "T1's rests, 7 joints each, in order": 'zastávky trajektorie T1, po 7 kloubech, v pořadí',
    'of v_max, every move': 'podíl v_max, při každém pohybu',
    'each rest [s]': 'každá zastávka [s]',
    'left out of the rest statistics after arriving [s]': 'po příjezdu vynecháno ze statistiky zastávky [s]',
    'spectral peaks reported per joint': 'počet hlášených spektrálních špiček na kloub',
    'motor on at [s]': 'zapnutí motoru v čase [s]',
    'motor off at [s], after on_s + 1': 'vypnutí motoru v čase [s], nejdříve on_s + 1',
    'recorded after switching off [s]': 'záznam po vypnutí [s]',
    'left out after switching on [s]': 'vynecháno po zapnutí [s]',
    "the brush on the shoe's vamp": 'kartáč na nártu boty',
    'the brush running on the shoe [s]; 0 skips the contact': 'kartáč běží na botě [s]; 0 kontakt vynechá',

    # Tooltips of the panels
    "The brush motor's output on the robot; switching on asks first and is refused while stopped":
        'Výstup motoru kartáče na robotu; před zapnutím se konzole zeptá a při zastavení zapnutí odmítne',
    'What the console asks of the output': 'Co konzole na výstupu požaduje',
    'What the robot reports on the output': 'Co robot na výstupu hlásí',
    "From the strongest line of the force spectrum: the brush's unbalance shakes fx":
        'Z nejsilnější čáry spektra síly: nevyváženost kartáče rozkmitává fx',
    'The spread of the measured fx over the last 2 s': 'Rozptyl změřené fx za poslední 2 s',
    "The loop's notch filter on the wrench, at the brush's frequency":
        'Pásmová zádrž smyčky na síle a momentu, na frekvenci kartáče',
    "The simulation's own rotor speed, to compare the estimate with":
        'Skutečné otáčky rotoru v simulaci, pro srovnání s odhadem',
    'The built-in test shoe': 'Vestavěná zkušební bota',
    'A shoe description (YAML) or a scanned mesh': 'Popis boty (YAML) nebo naskenovaná síť',
    'Each cleaning writes a new subfolder here': 'Každé čištění sem zapíše novou podsložku',
    'Ends the cleaning; the arm holds where it is': 'Ukončí čištění; rameno zůstane stát, kde je',
    'Moves the simulated shoe away from where the plan expects it': 'Posune simulovanou botu z místa, kde ji plán čeká',
    'Brushes the shoe (asks first)': 'Vykartáčuje botu (nejdřív se zeptá)',
    'The named poses (resources/poses.yaml)': 'Pojmenované polohy (resources/poses.yaml)',
    "Measure the tool's mass and centre of mass (the arm moves, after confirmation)":
        'Změří hmotnost a těžiště nástroje (rameno se po potvrzení pohne)',
    "The procedures of the thesis's chapter 9": 'Postupy z 9. kapitoly práce',
    'Each run writes a new subfolder here': 'Každý běh sem zapíše novou podsložku',
    "Shows the experiment's plan and asks before anything moves":
        'Ukáže plán experimentu a zeptá se, než se cokoli pohne',
    'Ends the experiment; the arm holds where it is': 'Ukončí experiment; rameno zůstane stát, kde je',
    "The last run's folder": 'Složka posledního běhu',
    'Moves the arm to the pose (asks first)': 'Přesune rameno do polohy (nejdřív se zeptá)',
    'How many seconds the plots show': 'Kolik sekund grafy ukazují',
    'Freezes the plots (control and recording go on); then scroll back':
        'Zastaví grafy (řízení i záznam běží dál); pak se dá posouvat zpět',
    'Back in time while paused, in 0.1 s steps': 'Zpět v čase při pozastavení, po 0,1 s',
    'The curves this plot shows': 'Křivky, které tento graf ukazuje',
    'Each recording goes into a new subfolder of this one': 'Každý záznam jde do nové podsložky této složky',
    'Choose the folder': 'Vybrat složku',
    "Every sample into samples.csv, the run's settings into meta.json":
        'Každý vzorek do samples.csv, nastavení běhu do meta.json',
    'Samples the recorder could not keep; anything but 0 means a gap in the file':
        'Vzorky, které záznam nestihl uložit; cokoli jiného než 0 znamená mezeru v souboru',
    'The time the console takes for one cycle: control and publishing':
        'Čas, který konzole potřebuje na jeden cyklus: řízení a předání dat',
    'How far the interval between two states is from the period': 'O kolik se interval mezi dvěma stavy liší od periody',
    "From a datagram's arrival to the reply sent": 'Od příchodu datagramu po odeslání odpovědi',
    "The display's own copy: its drops affect neither control nor recording":
        'Vlastní kopie pro zobrazení: její ztráty neovlivní řízení ani záznam',
    # The connection check's figures (core/check/connection_check.cpp, context check)
    'ACTIVE': 'AKTIVNÍ',
    'ON': 'ZAP.',
    'smartPAD %1, external A %2, external B %3, partner %4': 'smartPAD %1, externí A %2, externí B %3, partner %4',
    '%1 of %2 terminals set (%3); brush output %4': 'nastaveno %1 z %2 svorek (%3); výstup kartáče %4',
    'no monitoring message': 'žádná zpráva sledování',
    'sendPeriod not reported': 'sendPeriod nehlášena',
    'τ_ext not reported': 'τ_ext nehlášen',
    'no timestamps': 'žádná časová razítka',
    # The connection and timing panel
    'simulated cell, paced to the wall clock': 'simulovaná buňka, v reálném čase',
    'simulated cell, as fast as it runs': 'simulovaná buňka, tak rychle, jak stíhá',
}
