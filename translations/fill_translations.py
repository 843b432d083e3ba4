#!/usr/bin/env python3
"""Fills capek_cs.ts with the Czech texts below and capek_en.ts with the English sources.

Run after `lupdate -no-obsolete widgets app/capek-console -ts translations/capek_cs.ts
translations/capek_en.ts`; a source text without a Czech entry here is reported and left
unfinished (Qt then shows the English text)."""
import sys
import xml.etree.ElementTree as ET
from pathlib import Path

CS = {
    # Check connection (issue 15): the monitor-only check before anything moves
    'Check connection…': 'Zkontrolovat spojení…',
    'Over FRI only (--robot): a monitor-only check of the robot and its link':
        'Jen přes FRI (--robot): kontrola robota a spojení bez pohybu',
    'A monitor-only check of the robot and its link before anything moves (nothing moves)':
        'Kontrola robota a spojení před prvním pohybem (nic se nepohne)',
    'Check connection': 'Kontrola spojení',
    'A monitor-only session before anything moves: the console answers the robot with its own position and never commands motion, then judges the period, the connection\'s quality and latency, the robot\'s state and modes, the joints\' margins, the payload against the tool file, the e-stops and I/O, and the controller\'s clock.':
        'Relace jen pro sledování, než se cokoli pohne: konzole odpovídá robotu jeho vlastní polohou a nikdy nepřikazuje pohyb; pak posoudí periodu, kvalitu a zpoždění spojení, stav a režimy robota, rezervy kloubů, zátěž proti souboru nástroje, nouzová zastavení a I/O a hodiny řídicí jednotky.',
    'Duration': 'Doba trvání',
    'Report folder': 'Složka pro zprávu',
    'Choose…': 'Vybrat…',
    'Start check': 'Spustit kontrolu',
    'Close': 'Zavřít',
    'Finding': 'Zjištění',
    'Verdict': 'Výsledek',
    'Figure': 'Hodnota',
    'Folder for the check reports': 'Složka pro zprávy z kontrol',
    'Choose a folder for the report.': 'Vyberte složku pro zprávu.',
    'Not started: %1': 'Nespuštěno: %1',
    'Checking… the robot is answered with its own position; nothing moves.':
        'Kontroluje se… robotu se odpovídá jeho vlastní polohou; nic se nepohne.',
    'The check runs over FRI only: start the console with --robot HOST[:PORT].':
        'Kontrola běží jen přes FRI: spusťte konzoli s --robot HOST[:PORT].',
    "Waiting for the robot's FRI session…": 'Čeká se na relaci FRI robota…',
    'Connection': 'Spojení',
    'Period and receive multiplier': 'Perioda a násobitel příjmu',
    'Connection quality': 'Kvalita spojení',
    'Reply latency and missed periods': 'Zpoždění odpovědí a vynechané periody',
    'Session and motion': 'Relace a pohyb',
    'Safety state': 'Bezpečnostní stav',
    'Operation mode': 'Provozní režim',
    'Drives': 'Pohony',
    'Control mode': 'Režim řízení',
    'Joints and limit margins': 'Klouby a rezervy k mezím',
    'Payload (τ_ext at rest against the tool file)': 'Zátěž (τ_ext v klidu proti souboru nástroje)',
    'E-stop circuits': 'Obvody nouzového zastavení',
    'I/O box signals': 'Signály I/O boxu',
    'Clock and timestamp regularity': 'Hodiny a pravidelnost časových značek',
    'pass': 'vyhovuje',
    'warn': 'varování',
    'fail': 'nevyhovuje',
    'PASS': 'VYHOVUJE',
    'WARN': 'VAROVÁNÍ',
    'FAIL': 'NEVYHOVUJE',
    'Result: %1. Report: %2': 'Výsledek: %1. Zpráva: %2',
    'Result: %1. The report could not be written: %2': 'Výsledek: %1. Zprávu nelze zapsat: %2',
    'the connection check is running': 'probíhá kontrola spojení',
    'the connection check runs over FRI only (start the console with --robot)':
        'kontrola spojení běží jen přes FRI (spusťte konzoli s --robot)',
    'an experiment, a calibration, a cleaning or a check is running':
        'probíhá experiment, kalibrace, čištění nebo kontrola',
    'the duration must be 0.5–3600 s': 'doba trvání musí být 0,5–3600 s',
    'no folder for the report': 'chybí složka pro zprávu',
    'the robot is moving: start the check once it holds': 'robot se pohybuje: kontrolu spusťte, až bude stát',
    'cannot make the folder %1': 'složku %1 nelze vytvořit',
    # Shoe cleaning: finding the shoe first
    'Finding the shoe: touch %1 of %2 (the brush still)': 'Hledání boty: dotyk %1 z %2 (kartáč stojí)',
    'Shoe found %1, %2, %3 mm and %4° from where expected (fit %5 mm RMS); the strokes planned there.':
        'Bota nalezena %1, %2, %3 mm a %4° od očekávané polohy (shoda %5 mm RMS); tahy naplánovány tam.',
    'Resume finding the shoe from touch %1 of %2? The brush stays still until the strokes.':
        'Pokračovat v hledání boty od dotyku %1 z %2? Kartáč stojí až do tahů.',
    'Find the shoe by touching it at %1 points, then brush it where it is: %2 strokes, %3, pressing %4 N, the brush running.':
        'Najít botu dotykem v %1 bodech a pak ji kartáčovat tam, kde je: %2 tahů, %3, přítlak %4 N, kartáč běží.',
    'Planned where the touches found the shoe.': 'Naplánováno tam, kde dotyky botu našly.',
    'First %1 touches find where the shoe really is; the strokes are then planned there.':
        'Nejprve %1 dotyků zjistí, kde bota skutečně je; tahy se pak naplánují tam.',
    # One loop per session: what cannot act while an activity runs
    'an experiment or a calibration is running: apply the settings after it':
        'probíhá experiment nebo kalibrace: nastavení použijte až po ní',
    'an experiment or a calibration is running': 'probíhá experiment nebo kalibrace',
    # FRI link and the procedures' panel
    'no session with the robot: waiting for it': 'žádná relace s robotem: čeká se na ni',
    "unknown experiment '%1'": "neznámý experiment '%1'",
    'Refused: %1': 'Odmítnuto: %1',
    'Aborted: %1': 'Přerušeno: %1',
    'unknown experiment': 'neznámý experiment',
    'Run an experiment': 'Spustit experiment',
    'Start?': 'Spustit?',
    'Experiments (thesis chapter 9)': 'Experimenty (kapitola 9 práce)',
    'Experiment': 'Experiment',
    'waiting for confirmation': 'čeká na potvrzení',
    'Phase: %1': 'Fáze: %1',
    'Fix the marked parameter first': 'Nejprve opravte označený parametr',
    'Simulated cell: hardware inputs (not available over FRI)': 'Simulovaná buňka: hardwarové vstupy (přes FRI nedostupné)',
    "WAITING for the robot's FRI session": 'ČEKÁ na relaci FRI robotu',
    'Start the FRI application on the smartPAD; nothing moves until it is commanding':
        'Spusťte aplikaci FRI na smartPADu; nic se nepohne, dokud neřídí',
    'Session: %1, quality %2': 'Relace: %1, kvalita %2',
    'Session: none — waiting for the robot (%1 lost so far)': 'Relace: žádná — čeká se na robot (dosud ztraceno %1×)',
    'Reply latency: p50 %1 µs, p99.9 %2 µs (%3 replies, %4 late, %5 dropped)':
        'Latence odpovědi: p50 %1 µs, p99,9 %2 µs (%3 odpovědí, %4 pozdě, %5 zahozeno)',
    'Reply latency: — (no reply yet)': 'Latence odpovědi: — (zatím žádná odpověď)',
    'Session: embedded, always commanding': 'Relace: vestavěná, vždy řídí',
    'robot %1 over FRI %2': 'robot %1 přes FRI %2',
    'robot %1 over FRI': 'robot %1 přes FRI',
    'Datagrams refused: %1': 'Odmítnuté datagramy: %1',
    'no stop': 'bez zastavení',
    'software stop (console)': 'softwarové zastavení (konzole)',
    'smartPAD emergency stop': 'nouzové zastavení smartPADu',
    'external emergency stop': 'externí nouzové zastavení',
    "partner robot's emergency stop": 'nouzové zastavení partnerského robotu',
    'robot safety stop': 'bezpečnostní zastavení robotu',
    'drives off': 'pohony vypnuty',
    'link silent': 'spojení mlčí',
    'non-finite measurement': 'nekonečné nebo neplatné měření',
    'non-finite command': 'nekonečný nebo neplatný příkaz',
    'command step too large': 'příliš velký krok příkazu',
    'joint limit margin': 'rezerva u limitu kloubu',
    'force/torque limit': 'limit síly/momentu',
    'connection quality too low': 'příliš nízká kvalita spojení',
    'link lost': 'spojení ztraceno',
    'unknown (%1)': 'neznámý (%1)',
    'normal': 'normální',
    'safety stop 0': 'bezpečnostní zastavení 0',
    'safety stop 1': 'bezpečnostní zastavení 1',
    'safety stop 2': 'bezpečnostní zastavení 2',
    'T1 (reduced speed)': 'T1 (snížená rychlost)',
    'T2': 'T2',
    'automatic': 'automatický',
    'off': 'vyp.',
    'switching': 'přepíná',
    'on': 'zap.',
    'idle': 'nečinné',
    'monitoring (wait)': 'sledování (čeká)',
    'monitoring (ready)': 'sledování (připraveno)',
    'commanding (wait)': 'řízení (čeká)',
    'commanding (active)': 'řízení (aktivní)',
    'poor': 'špatná',
    'fair': 'slušná',
    'good': 'dobrá',
    'excellent': 'výborná',
    'Brush motor': 'Motor kartáče',
    'Start the brush motor?': 'Spustit motor kartáče?',
    'Speed from the force spectrum: —': 'Otáčky ze spektra síly: —',
    'Force noise: —': 'Šum síly: —',
    'Speed from the force spectrum: %1 rpm (%2 Hz, %3 N)': 'Otáčky ze spektra síly: %1 ot/min (%2 Hz, %3 N)',
    'Speed from the force spectrum: no brush line': 'Otáčky ze spektra síly: kartáč ve spektru není',
    'Force noise (fx, σ over 2 s): %1 N': 'Šum síly (fx, σ za 2 s): %1 N',
    'Switch brush OFF': 'Vypnout kartáč',
    'Switch brush ON…': 'Zapnout kartáč…',
    'Commanded output: %1': 'Povelový výstup: %1',
    'Reported by the robot: %1': 'Hlášeno robotem: %1',
    'stated delay %1 ms': 'udávané zpoždění %1 ms',
    "Notch filter: — (the console's loop is not running)": 'Pásmová zádrž: — (smyčka konzole neběží)',
    'Notch filter: inactive (brush off or notch disabled); centre %1 Hz, %2':
        'Pásmová zádrž: neaktivní (kartáč vypnut nebo zádrž zakázána); střed %1 Hz, %2',
    'Notch filter: active at %1 Hz, tracking the brush at %2 Hz (%3 N); %4':
        'Pásmová zádrž: aktivní na %1 Hz, sleduje kartáč na %2 Hz (%3 N); %4',
    'Notch filter: active at %1 Hz, brush frequency not tracked yet; %2':
        'Pásmová zádrž: aktivní na %1 Hz, frekvence kartáče zatím nesledována; %2',
    '%1 %': '%1 %',
    "the robot's session is refused: %1":
        'relace robotu je odmítnuta: %1',
    "REFUSED: the robot's FRI period is %1 ms, at which the console's settings are not valid":
        'ODMÍTNUTO: perioda FRI robotu je %1 ms a nastavení konzole pro ni neplatí',
    "Nothing is commanded: the robot is answered with its own position. %1. Change the settings, or the FRI application's send period, and start it again.":
        'Nic se neřídí: robotu se odpovídá jeho vlastní polohou. %1. Změňte nastavení nebo periodu odesílání aplikace FRI a spusťte ji znovu.',
    'T1: the flange at most %1 mm/s': 'T1: příruba nejvýše %1 mm/s',
    "Period: %1 ms (the robot's FRI period, followed)":
        'Perioda: %1 ms (perioda FRI robotu, sledovaná)',
    'Simulated rotor speed (for comparison): %1 rpm': 'Simulované otáčky rotoru (pro srovnání): %1 ot/min',
    "unknown pose '%1'": "neznámá poloha '%1'",
    "no built-in tool for the cell's mount": 'pro nástroj buňky není vestavěný popis',
    "period_s: must be the link's period, %1 s": 'period_s: musí být perioda spojení, %1 s',
    'the robot is stopped: acknowledge the stop first': 'robot stojí: nejprve potvrďte zastavení',
    'an experiment is running': 'běží experiment',
    'the target is outside the joint limits': 'cíl je mimo limity kloubů',
    'an experiment is already running': 'experiment už běží',
    'cannot create %1: %2': 'nelze vytvořit %1: %2',
    'stopped before the experiment began': 'zastaveno před začátkem experimentu',
    '%1: %2 mm (expected %3 mm), τ63 %4 s, overshoot %5%6\n': '%1: %2 mm (očekáváno %3 mm), τ63 %4 s, překmit %5%6\n',
    ' (not settled)': ' (neustáleno)',
    'aborted: %1\n': 'přerušeno: %1\n',
    '%1 samples, %2 drops': '%1 vzorků, %2 ztracených',
    'Completed.': 'Dokončeno.',
    'Not completed.': 'Nedokončeno.',
    'unknown pose %1': 'neznámá poloha %1',
    'Move the robot': 'Pohyb robotu',
    'Move the arm to %1 now?': 'Přesunout rameno nyní do %1?',
    'Simulated forces': 'Simulované síly',
    'The arm moves to P3, then forces of ±%1 N are simulated along %2. Start?':
        'Rameno přejede do P3, pak se simulují síly ±%1 N v ose %2. Spustit?',
    'Running…': 'Běží…',
    'Motion': 'Pohyb',
    'Pose': 'Poloha',
    'Move…': 'Přesunout…',
    'Simulated forces (thesis 9.4)': 'Simulované síly (práce 9.4)',
    'Axis': 'Osa',
    'Force': 'Síla',
    'Hold each level': 'Držet každou úroveň',
    'Output folder': 'Výstupní složka',
    'Run…': 'Spustit…',
    'Abort': 'Přerušit',
    'Open output folder': 'Otevřít výstupní složku',
    'Acknowledge the stop first': 'Nejprve potvrďte zastavení',
    'Capek Console — %1': 'Konzole Čapek — %1',
    'Main toolbar': 'Hlavní lišta',
    'SOFTWARE STOP (Esc)': 'SOFTWAROVÉ ZASTAVENÍ (Esc)',
    'Software stop: the console latches a stop; this is not the hardware emergency stop':
        'Softwarové zastavení: konzole zastaví a zablokuje pohyb; nejde o hardwarové nouzové zastavení',
    'Acknowledge': 'Potvrdit',
    'Safety and I/O box': 'Bezpečnost a I/O box',
    '3D view': '3D pohled',
    'Stiffness and gains': 'Tuhost a zesílení',
    'Motion and experiments': 'Pohyb a experimenty',
    'Recording': 'Záznam',
    'Connection and timing': 'Spojení a časování',
    '&File': '&Soubor',
    '&Quit': '&Konec',
    '&View': '&Zobrazit',
    '&Language': '&Jazyk',
    '&Settings': '&Nastavení',
    'OpenGL plot series (from the next start)': 'Grafy přes OpenGL (od příštího spuštění)',
    'Settings %1': 'Nastavení %1',
    't = %1 s': 't = %1 s',
    'Window': 'Okno',
    'Resume': 'Pokračovat',
    'Pause': 'Pozastavit',
    'Scroll back': 'Posun zpět',
    'Wrench at the flange (tool-compensated) [N, Nm]': 'Síly a momenty na přírubě (kompenzace nástroje) [N, Nm]',
    'External joint torques τ_ext [Nm]': 'Vnější momenty v kloubech τ_ext [Nm]',
    'Deflection x_d (light) and p − r (dark) [mm]': 'Výchylka x_d (světle) a p − r (tmavě) [mm]',
    '3D view: no OpenGL on this display': '3D pohled: na tomto displeji není OpenGL',
    'Joint positions [°]': 'Polohy kloubů [°]',
    'Wrench': 'Síly',
    'τ_ext': 'τ_ext',
    'Deflection': 'Výchylka',
    'Joints': 'Klouby',
    'time [s]': 'čas [s]',
    'Recording folder': 'Složka záznamů',
    'Recording (CSV + meta.json)': 'Záznam (CSV + meta.json)',
    'Folder': 'Složka',
    'Browse…': 'Procházet…',
    'Stop recording': 'Zastavit záznam',
    'Start recording': 'Spustit záznam',
    'Recording to %1': 'Zaznamenává se do %1',
    'Not recording': 'Nezaznamenává se',
    'Last recording: %1': 'Poslední záznam: %1',
    'Samples: %1': 'Vzorky: %1',
    'Drops: %1': 'Ztracené: %1',
    'File size: %1': 'Velikost souboru: %1',
    'Safety state': 'Stav bezpečnosti',
    'smartPAD e-stop': 'Nouzové zastavení smartPADu',
    'External e-stop, channel A (signals 1, 2)': 'Externí nouzové zastavení, kanál A (signály 1, 2)',
    'External e-stop, channel B (signals 10, 11)': 'Externí nouzové zastavení, kanál B (signály 10, 11)',
    'Partner robot circuit': 'Okruh partnerského robotu',
    'Robot safety state': 'Bezpečnostní stav robotu',
    'Operation mode': 'Provozní režim',
    'Drives (A1…A7)': 'Pohony (A1…A7)',
    'Link session': 'Relace spojení',
    'Link quality': 'Kvalita spojení',
    'Supervisor (latched)': 'Dohled (zablokováno)',
    'Simulated cell: hardware inputs': 'Simulovaná buňka: hardwarové vstupy',
    'Press smartPAD e-stop': 'Stisknout e-stop smartPADu',
    'Open external channel A': 'Rozpojit externí kanál A',
    'Open external channel B': 'Rozpojit externí kanál B',
    "Press partner's e-stop": 'Stisknout e-stop partnera',
    'Jumper plug fitted (robots apart)': 'Propojka zasunuta (bez partnera)',
    'I/O box (40 signals)': 'I/O box (40 signálů)',
    'No.': 'Č.',
    'Signal': 'Signál',
    'Value': 'Hodnota',
    'PRESSED': 'STISKNUTO',
    'released': 'uvolněno',
    'OPEN (stop)': 'ROZPOJENO (stop)',
    'closed': 'sepnuto',
    'jumper plug': 'propojka',
    'cross-link': 'křížové propojení',
    'none': 'žádné',
    'all %1': 'všechny %1',
    'Load controller settings': 'Načíst nastavení regulátoru',
    'YAML (*.yaml *.yml);;All files (*)': 'YAML (*.yaml *.yml);;Všechny soubory (*)',
    'Save controller settings': 'Uložit nastavení regulátoru',
    'YAML (*.yaml *.yml)': 'YAML (*.yaml *.yml)',
    'Compliance controller': 'Regulátor poddajnosti',
    'Mode': 'Režim',
    'thesis (joint P regulator)': 'podle práce (P regulátor kloubů)',
    'robust (Cartesian admittance)': 'robustní (kartézská admitance)',
    'Stiffness K (x y z | rx ry rz)': 'Tuhost K (x y z | rx ry rz)',
    'Joint gains K_p (A1…A7)': 'Zesílení kloubů K_p (A1…A7)',
    'Virtual mass M (robust mode)': 'Virtuální hmotnost M (robustní režim)',
    'Damping ratio ζ (robust mode)': 'Poměrný útlum ζ (robustní režim)',
    'Force reference F_ref': 'Žádaná síla F_ref',
    'N/m | Nm/rad': 'N/m | Nm/rad',
    '1': '1',
    'kg | kg·m²': 'kg | kg·m²',
    'N | Nm': 'N | Nm',
    'Apply': 'Použít',
    'Revert': 'Vrátit',
    'Load…': 'Načíst…',
    'Save…': 'Uložit…',
    '%1[%2]: not a number': '%1[%2]: není číslo',
    'Active settings: %1 — edited: %2 (not applied)': 'Aktivní nastavení: %1 — upravené: %2 (nepoužito)',
    'Active settings: %1': 'Aktivní nastavení: %1',
    'the edited settings are not valid: %1': 'upravené nastavení není platné: %1',
    'Clears a latched stop once its cause is gone (resets the cabinet first)':
        'Zruší zablokované zastavení, jakmile pomine příčina (nejprve resetuje rozvaděč)',
    'STOPPED: %1': 'ZASTAVENO: %1',
    'Acknowledge refused: %1': 'Potvrzení odmítnuto: %1',
    'RUNNING — experiment in progress': 'CHOD — probíhá experiment',
    'Software stop (Esc) aborts it': 'Softwarové zastavení (Esc) jej přeruší',
    'RUNNING — motion allowed': 'CHOD — pohyb povolen',
    'No stop latched': 'Žádné zablokované zastavení',
    'smartPAD e-stop pressed': 'nouzové zastavení smartPADu stisknuto',
    'external e-stop open': 'externí nouzové zastavení rozpojeno',
    'partner circuit open': 'okruh partnera rozpojen',
    'cabinet: %1': 'rozvaděč: %1',
    'Hardware e-stops: all released': 'Hardwarová nouzová zastavení: všechna uvolněna',
    'Hardware: %1': 'Hardware: %1',
    'Connected to: %1 (%2)': 'Připojeno k: %1 (%2)',
    'Period: %1 ms': 'Perioda: %1 ms',
    'Cycle cost: median %1 µs, p99 %2 µs': 'Doba cyklu: medián %1 µs, p99 %2 µs',
    'Cycle jitter: median %1 µs, p99 %2 µs': 'Kolísání cyklu: medián %1 µs, p99 %2 µs',
    'Link latency: — (embedded simulation, no network)': 'Zpoždění spojení: — (vestavěná simulace, bez sítě)',
    'GUI: drains every %1 ms, %2 samples dropped by the GUI ring': 'GUI: vybírá každých %1 ms, %2 vzorků ztraceno v kruhu GUI',
    'embedded simulated cell': 'vestavěná simulovaná buňka',
    # The tool calibration wizard (issue 8)
    'Baseline file': 'Soubor referenčního měření',
    'Calibration baselines (*.json)': 'Referenční měření kalibrace (*.json)',
    'Tool calibration': 'Kalibrace nástroje',
    'Start': 'Spustit',
    '< Back': '< Zpět',
    'Next >': 'Další >',
    'Finish': 'Dokončit',
    'Cancel': 'Zrušit',
    "Calibrate the tool's weight": 'Kalibrace hmotnosti nástroje',
    'Mass, centre of mass and wrench offset from the wrench at still poses':
        'Hmotnost, těžiště a offset silového vektoru z měření v klidových polohách',
    "<p>The arm moves the tool to <b>%1 orientations</b> around one point above the shoe stand, waits until it is still and records the wrench at each pose for a second. From these the console finds the tool's mass, centre of mass and the wrench offset, and, with the brush motor running, the motor's switch-on shift. This takes about <b>%2 min</b>.</p><p><b>The arm moves.</b> Before every move the target pose is shown in blue in the 3D view and you are asked to confirm. Mount the tool and keep it <b>free</b>: nothing may touch the tool, the brush or the cable during the recordings (a disturbed recording is repeated).</p><p>Abort or Cancel at any step: the robot holds where it is under a latched stop (Acknowledge to continue).</p>":
        '<p>Rameno natočí nástroj do <b>%1 orientací</b> kolem jednoho bodu nad stojanem boty, počká, až se '
        'ustálí, a v každé poloze sekundu zaznamenává silový vektor. Z toho konzole určí hmotnost nástroje, jeho '
        'těžiště a offset silového vektoru a při běžícím motoru kartáče i posun po jeho zapnutí. Trvá to asi '
        '<b>%2 min</b>.</p><p><b>Rameno se pohybuje.</b> Před každým pohybem se cílová poloha zobrazí modře '
        've 3D pohledu a budete požádáni o potvrzení. Namontujte nástroj a nechte jej <b>volný</b>: během '
        'záznamu se nástroje, kartáče ani kabelu nesmí nic dotýkat (narušený záznam se opakuje).</p>'
        '<p>Přerušit nebo zrušit lze v kterémkoli kroku: robot zůstane stát na místě se zablokovaným zastavením '
        '(pokračujte potvrzením).</p>',
    'Poses:': 'Polohy:',
    'Brush motor:': 'Motor kartáče:',
    'off (the weight only)': 'vypnutý (jen hmotnost)',
    'on (needs a baseline)': 'zapnutý (vyžaduje referenční měření)',
    "off, then on (the weight and the motor's shift)": 'vypnutý, pak zapnutý (hmotnost i posun od motoru)',
    'Baseline (optional):': 'Referenční měření (volitelné):',
    'a file from capek calibrate --mount none': 'soubor z capek calibrate --mount none',
    "Keep the current tool's flange part; the rest is the brush motor":
        'Ponechat přírubu současného nástroje; zbytek je motor kartáče',
    'Calibrating': 'Kalibrace probíhá',
    'Every move is confirmed first; the estimate appears from the sixth pose':
        'Každý pohyb se nejprve potvrzuje; odhad se objeví od šesté polohy',
    'Abort (the robot holds)': 'Přerušit (robot zastaví)',
    'Brush': 'Kartáč',
    'State': 'Stav',
    'Attempts': 'Pokusy',
    'Residual force [N]': 'Zbytková síla [N]',
    'Residual moment [N·m]': 'Zbytkový moment [N·m]',
    'Result': 'Výsledek',
    'The calibrated tool beside the tool the controller uses now':
        'Kalibrovaný nástroj vedle nástroje, který řízení používá nyní',
    'Current: %1': 'Současný: %1',
    'Calibrated': 'Kalibrovaný',
    'Save tool file…': 'Uložit soubor nástroje…',
    'Apply to the controller': 'Použít v řízení',
    'Baseline: %1': 'Referenční měření: %1',
    'No calibration poses from here: %1': 'Odsud nejsou kalibrační polohy: %1',
    'A stop is latched: acknowledge it first': 'Zastavení je zablokováno: nejprve je potvrďte',
    'An experiment is running': 'Probíhá experiment',
    "Baseline: %1 poses, apparent mass %2 kg (the arm's model error), subtracted":
        'Referenční měření: %1 poloh, zdánlivá hmotnost %2 kg (chyba modelu ramene), odečte se',
    "No baseline: the arm's model error (about 1 % of the mass) stays in the result":
        'Bez referenčního měření: chyba modelu ramene (asi 1 % hmotnosti) zůstane ve výsledku',
    'Estimate: from the sixth recorded pose': 'Odhad: od šesté zaznamenané polohy',
    'Not started: %1': 'Nespuštěno: %1',
    'Waiting for the first confirmation': 'Čeká se na první potvrzení',
    'awaiting confirmation': 'čeká na potvrzení',
    'Pose %1 of %2 (brush %3): confirm the move (the target is shown in blue in the 3D view)':
        'Poloha %1 z %2 (kartáč %3): potvrďte pohyb (cíl je modře ve 3D pohledu)',
    '%1: mass [kg]': '%1: hmotnost [kg]',
    '%1: centre of mass [mm]': '%1: těžiště [mm]',
    'Move the arm to calibration pose %1 of %2 (brush %3)? The target is shown in blue in the 3D view; the arm moves with compliance off. Keep clear of it.':
        'Přesunout rameno do kalibrační polohy %1 z %2 (kartáč %3)? Cíl je modře ve 3D pohledu; rameno se pohybuje '
        's vypnutou poddajností. Nezdržujte se v jeho dosahu.',
    'Calibration: move the arm?': 'Kalibrace: pohnout ramenem?',
    'not confirmed': 'nepotvrzeno',
    'moving': 'pohyb',
    'settling': 'ustalování',
    'recording': 'záznam',
    'disturbed: repeating': 'narušeno: opakuje se',
    'brush spinning up': 'kartáč se roztáčí',
    'Pose %1 of %2 (brush %3): %4': 'Poloha %1 z %2 (kartáč %3): %4',
    'recorded': 'zaznamenáno',
    'Estimate (brush %1, %2 poses): mass %3 kg, centre of mass %4 mm, offset f %5 N, m %6 N·m; condition number %7':
        'Odhad (kartáč %1, %2 poloh): hmotnost %3 kg, těžiště %4 mm, offset f %5 N, m %6 N·m; číslo podmíněnosti %7',
    'Estimate: from the sixth recorded pose (%1 recorded)': 'Odhad: od šesté zaznamenané polohy (zaznamenáno %1)',
    'Completed: %1 recordings, %2 repeated after a disturbance. Next: the result.':
        'Dokončeno: %1 záznamů, %2 opakováno po narušení. Dále: výsledek.',
    'Not completed: %1. The robot holds where it is; acknowledge the stop to continue.':
        'Nedokončeno: %1. Robot stojí na místě; pro pokračování potvrďte zastavení.',
    '%1 poses, condition number %2 (refused above %3), largest residual %4 N, %5 recordings repeated; baseline %6.':
        '%1 poloh, číslo podmíněnosti %2 (odmítá se nad %3), největší zbytek %4 N, opakováno %5 záznamů; '
        'referenční měření %6.',
    'subtracted': 'odečteno',
    "none (the arm's model error is in the result)": 'žádné (chyba modelu ramene je ve výsledku)',
    'total mass [kg]': 'celková hmotnost [kg]',
    'centre of mass [mm]': 'těžiště [mm]',
    'wrench offset, force [N]': 'offset, síla [N]',
    'wrench offset, moment [N·m]': 'offset, moment [N·m]',
    'brush-on offset, force [N]': 'offset při zapnutém kartáči, síla [N]',
    'not measured (kept)': 'neměřeno (ponecháno)',
    'no calibrated tool': 'žádný kalibrovaný nástroj',
    '%1: cannot be written': '%1: nelze zapsat',
    'Saved: %1': 'Uloženo: %1',
    'Save the tool file': 'Uložit soubor nástroje',
    'Tool files (*.yaml)': 'Soubory nástrojů (*.yaml)',
    'Applied: the controller compensates the calibrated tool (%1 kg) from its next cycle':
        'Použito: řízení kompenzuje kalibrovaný nástroj (%1 kg) od příštího cyklu',
    'Apply the calibrated tool?': 'Použít kalibrovaný nástroj?',
    'Apply the calibrated tool (%1 kg) to the controller? The compensated force changes at once; with compliance on the arm may move by the difference.':
        'Použít kalibrovaný nástroj (%1 kg) v řízení? Kompenzovaná síla se změní okamžitě; se zapnutou '
        'poddajností se rameno může o rozdíl pohnout.',
    'Not applied: %1': 'Nepoužito: %1',
    'a calibration is running': 'probíhá kalibrace',
    'an experiment or a calibration is already running': 'experiment nebo kalibrace už probíhá',
    'Calibrate tool…': 'Kalibrovat nástroj…',
    "Measure the tool's mass, centre of mass and offsets (the arm moves, after confirmation)":
        'Změřit hmotnost, těžiště a offsety nástroje (rameno se pohybuje, po potvrzení)',
    # The Clean shoe panel (issue 14)
    'an experiment, a calibration or a cleaning is running: apply the settings after it':
        'probíhá experiment, kalibrace nebo čištění: nastavení použijte až po něm',
    'a cleaning is running': 'probíhá čištění',
    'an experiment, a calibration or a cleaning is already running': 'již probíhá experiment, kalibrace nebo čištění',
    'an experiment, a calibration or a cleaning is running': 'probíhá experiment, kalibrace nebo čištění',
    'the shoe has no surface to brush': 'bota nemá povrch ke kartáčování',
    "the shoe's shift is the simulated cell's: on the robot the shoe is where it stands":
        'posun boty patří simulované buňce: u robotu stojí bota tam, kde stojí',
    '%1 is a scanned mesh: the simulated cell builds shoes from primitives only; brush it on the robot':
        '%1 je naskenovaná síť: simulovaná buňka staví boty jen z primitiv; kartáčujte ji na robotu',
    'the plan cannot be made: %1': 'plán nelze sestavit: %1',
    'Clean shoe': 'Čištění boty',
    '&Yes': '&Ano',
    'sole': 'podešev',
    'toe': 'špička',
    'vamp': 'nárt',
    'quarters': 'boky',
    'heel': 'pata',
    '&No': '&Ne',
    'RUNNING — shoe cleaning in progress': 'BĚŽÍ — probíhá čištění boty',
    'Software stop (Esc) stops it; after the Acknowledge you are asked whether to resume':
        'Softwarové zastavení (Esc) je zastaví; po potvrzení zastavení přijde dotaz, zda pokračovat',
    'The shoe is set down where it is shown in blue when the run starts.':
        'Po spuštění se bota postaví tam, kde je zobrazena modře.',
    'about %1 s': 'asi %1 s',
    'about %1 min': 'asi %1 min',
    'about %1 min %2 s': 'asi %1 min %2 s',
    "The arm's first target is shown in blue in the 3D view. Keep clear of the arm.":
        'První cíl ramene je modře ve 3D pohledu. Nevstupujte do dosahu ramene.',
    'Resume from stroke %1 of %2 (%3)? The brush runs again, pressing %4 N.':
        'Pokračovat od tahu %1 z %2 (%3)? Kartáč se znovu rozběhne, přítlak %4 N.',
    'Brush the shoe: %1 strokes, %2, pressing %3 N, the brush running.':
        'Kartáčovat botu: počet tahů %1, %2, přítlak %3 N, kartáč běží.',
    'N, last %1 s': 'N, posledních %1 s',
    'Open a shoe file': 'Otevřít soubor boty',
    'Shoe files (*.yaml *.yml);;All files (*)': 'Soubory bot (*.yaml *.yml);;Všechny soubory (*)',
    'Cannot use %1:\n%2': '%1 nelze použít:\n%2',
    '%1 strokes, %2 (estimated), on %3': 'Počet tahů %1, %2 (odhad), bota %3',
    '%1. %2 (%3, %4 s)': '%1. %2 (%3, %4 s)',
    'Resume the cleaning?': 'Pokračovat v čištění?',
    'Clean the shoe?': 'Vyčistit botu?',
    'Completed: %1 of %2 strokes brushed.': 'Dokončeno: vykartáčováno %1 z %2 tahů.',
    'Aborted in stroke %1 of %2: %3': 'Přerušeno v tahu %1 z %2: %3',
    'Not completed (stroke %1 of %2): %3': 'Nedokončeno (tah %1 z %2): %3',
    'Resumed after a stop: %1×': 'Pokračování po zastavení: %1×',
    'Normal-force RMS error: %1 N (target ≤ 1 N)': 'RMS chyba normálové síly: %1 N (cíl ≤ 1 N)',
    'Largest contact force: %1 N': 'Největší kontaktní síla: %1 N',
    'Upper brushed: %1 % (target ≥ 95 %)': 'Vykartáčovaný svršek: %1 % (cíl ≥ 95 %)',
    'Duration: %1 s (estimated %2 s)': 'Doba: %1 s (odhad %2 s)',
    'Forces from the physics (the simulated contact force).': 'Síly z fyziky (simulovaná kontaktní síla).',
    "Forces from the controller's estimate (its wrench along the planned normal).":
        'Síly z odhadu regulátoru (jeho síla podél plánované normály).',
    'Files in %1: %2': 'Soubory v %1: %2',
    'Figures: %1': 'Obrázky: %1',
    'Shoe': 'Bota',
    'built-in (%1)': 'vestavěná (%1)',
    '%1 (%2)': '%1 (%2)',
    'Built-in': 'Vestavěná',
    'Open…': 'Otevřít…',
    'Brushing': 'Kartáčování',
    'Force [N]': 'Síla [N]',
    'Limit [N]': 'Mez [N]',
    'Speed [mm/s]': 'Rychlost [mm/s]',
    'Spacing [mm]': 'Rozteč [mm]',
    'The normal force the brush presses with, 1–30 N': 'Normálová síla, kterou kartáč tlačí, 1–30 N',
    'Above this force the arm stops (latched)': 'Nad touto silou se rameno zastaví (s blokováním)',
    "The roller's speed along a stroke": 'Rychlost válce podél tahu',
    'The distance between neighbouring strokes': 'Vzdálenost sousedních tahů',
    'Shoe shift (simulated cell)': 'Posun boty (simulovaná buňka)',
    'dx [mm]': 'dx [mm]',
    'dy [mm]': 'dy [mm]',
    'dz [mm]': 'dz [mm]',
    'yaw [°]': 'natočení [°]',
    'Where the shoe really stands against where the plan expects it: the plan does not know the shift; the touches find the shoe and the force its surface.':
        'Kde bota skutečně stojí oproti tomu, kde ji čeká plán: plán posun nezná; botu najdou dotyky a její povrch síla.',
    'Only with the embedded simulated cell: on the robot the shoe is where it stands.':
        'Jen u vestavěné simulované buňky: u robotu stojí bota tam, kde stojí.',
    'Clean the shoe': 'Vyčistit botu',
    'Preview': 'Náhled',
    'Plan the strokes and show them in the 3D view; nothing moves': 'Naplánuje tahy a ukáže je ve 3D pohledu; nic se nepohne',
    'Overall': 'Celkem',
    'The plan cannot be made: %1': 'Plán nelze sestavit: %1',
    'Preview plans the strokes (nothing moves).': 'Náhled naplánuje tahy (nic se nepohne).',
    'Waiting for confirmation': 'Čeká na potvrzení',
    'Stroke %1 of %2: %3': 'Tah %1 z %2: %3',
    'Stopped: acknowledge to be asked whether to resume from it': 'Zastaveno: po potvrzení zastavení přijde dotaz, zda od něj pokračovat',
    'Normal force: %1 N (reference %2 N; %3)': 'Normálová síla: %1 N (požadovaná %2 N; %3)',
    'the simulated contact force': 'simulovaná kontaktní síla',
    "the controller's estimate": 'odhad regulátoru',
    'Coverage: %1 % of the upper (%2 of %3 cells brushed; green in the 3D view)':
        'Pokrytí: %1 % svršku (vykartáčováno %2 z %3 buněk; zeleně ve 3D pohledu)',
}


def fill(path: Path, czech: bool) -> int:
    tree = ET.parse(path)
    missing = 0
    for msg in tree.getroot().iter('message'):
        src = msg.find('source').text or ''
        tr = msg.find('translation')
        text = CS.get(src) if czech else src
        if text is None:
            print(f'{path.name}: no translation for {src!r}', file=sys.stderr)
            missing += 1
            tr.set('type', 'unfinished')
            continue
        tr.text = text
        tr.attrib.pop('type', None)
    tree.write(path, encoding='utf-8', xml_declaration=True)
    return missing


here = Path(__file__).resolve().parent
# More Czech texts in translations/cs_*.py (each defines CS = {...}), one file per area, so that
# work on different panels does not edit the same dictionary.
for extra in sorted(here.glob('cs_*.py')):
    scope = {}
    exec(extra.read_text(encoding='utf-8'), scope)
    for src, text in scope['CS'].items():
        if src in CS and CS[src] != text:
            print(f'{extra.name}: {src!r} already translated differently', file=sys.stderr)
        CS[src] = text
m = fill(here / 'capek_cs.ts', True) + fill(here / 'capek_en.ts', False)
sys.exit(1 if m else 0)
