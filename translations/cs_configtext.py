# The configuration files' errors (core/config, the settings, the tool file) and the connection
# check's figures and details (core/check): phrases of the core (CAPEK_PHRASE), issue 16.
CS = {
    # YAML files (core/config/yaml_reader.cpp, robot_yaml.cpp, io_box.cpp, named_poses.cpp)
    'cannot open the file': 'soubor nelze otevřít',
    'YAML syntax error: %1': 'chyba syntaxe YAML: %1',
    'expected a map of keys': 'očekávána mapa klíčů',
    'unknown key (expected one of: %1)': 'neznámý klíč (očekáván jeden z: %1)',
    'missing required key': 'chybí povinný klíč',
    'expected a list': 'očekáván seznam',
    'expected exactly %1 entries, got %2': 'počet položek má být přesně %1, zadáno %2',
    'expected a number': 'očekáváno číslo',
    "expected a number, got '%1'": 'očekáváno číslo, zadáno „%1“',
    "must be a finite number, got '%1'": 'musí být konečné číslo, zadáno „%1“',
    'expected a string': 'očekáván text',
    'expected true or false': 'očekáváno true nebo false',
    'must be greater than position_min_deg': 'musí být větší než position_min_deg',
    'must lie within ±360°': 'musí ležet v rozsahu ±360°',
    'must be positive': 'musí být kladné',
    'not a physical inertia (must be positive definite, principal moments obeying the triangle inequality)':
        'nefyzikální setrvačnost (musí být pozitivně definitní a hlavní momenty musí splňovat trojúhelníkovou nerovnost)',
    'must be %1 (signals in order)': 'musí být %1 (signály v pořadí)',
    "unknown role '%1' (none, estop_external_a, estop_external_b, estop_partner, brush_output)":
        'neznámá role „%1“ (none, estop_external_a, estop_external_b, estop_partner, brush_output)',
    'expected a map of named poses': 'očekávána mapa pojmenovaných poloh',
    # The controller settings (core/control/controller_settings.cpp)
    'must lie in [%1, %2], got %3': 'musí být v rozsahu %1 až %2, zadáno %3',
    "expected thesis or robust, got '%1'": 'očekáváno thesis nebo robust, zadáno „%1“',
    # The tool file (core/control/tool.cpp)
    'must not be empty': 'nesmí být prázdné',
    'must be positive, got %1': 'musí být kladné, zadáno %1',
    'must lie within %1 m of the flange (metres, not millimetres)':
        'musí ležet nejvýše %1 m od příruby (v metrech, ne v milimetrech)',
    'must be within ±360°': 'musí být v rozsahu ±360°',
    'must be positive and at most 0.5 m, got %1': 'musí být kladné a nejvýše 0,5 m, zadáno %1',
    'expected a list of parts (empty for no tool)': 'očekáván seznam částí (bez nástroje prázdný)',
    'at most %1 parts, got %2': 'počet částí: nejvýše %1, zadáno %2',
    "duplicate part name '%1' (also %2)": 'opakovaný název části „%1“ (také %2)',
    "total mass %1 kg exceeds the iiwa 7's payload of %2 kg": 'celková hmotnost %1 kg překračuje nosnost iiwa 7 (%2 kg)',
    # The connection check (core/check/connection_check.cpp): figures
    '+%1': '+%1',
    '≥ %1': '≥ %1',
    '%1; %2': '%1; %2',
    "sendPeriod %1 ms × receiveMultiplier %2 = %3 ms (the controller settings' period: %4 ms)":
        'sendPeriod %1 ms × receiveMultiplier %2 = %3 ms (perioda v nastavení regulátoru: %4 ms)',
    'EXCELLENT %1 %, GOOD %2 %, FAIR %3 %, POOR %4 % of %5 states; last %6':
        'EXCELLENT %1 %, GOOD %2 %, FAIR %3 %, POOR %4 % (počet stavů: %5); poslední %6',
    'p50 %1 µs, p99.9 %2 µs; %3 late replies (the hold sent instead), %4 periods missed (lost, or held by the link while the check was late); %5 answered of %6 received':
        'p50 %1 µs, p99.9 %2 µs; pozdní odpovědi: %3 (místo nich odeslána držená poloha), vynechané periody: %4 '
        '(ztracené, nebo pozdržené spojením, když kontrola nestihla odpovědět); přijato: %6, zodpovězeno: %5',
    '%1; measured joints moved at most %2° over %3 s': '%1; změřené klouby se za %3 s pohnuly nejvýše o %2°',
    '%1 during the run': '%1 během kontroly',
    'smallest margin A%1 %2° (limits of %3)': 'nejmenší rezerva A%1 %2° (meze robota %3)',
    "mismatch %1 N at the flange (flange frame [%2, %3, %4] N; ≈ %5 kg): measured %6 N, tool file '%7' %8 N":
        'rozdíl %1 N na přírubě (v souřadnicích příruby [%2; %3; %4] N; ≈ %5 kg): změřeno %6 N, '
        'soubor nástroje „%7“ %8 N',
    'spacing %1–%2 ms (p99 %3 ms) against %4 ms; from the cycles p99 %5 ms, max %6 ms; drift %7 ppm against this PC; offset %8 s':
        'rozestup %1–%2 ms (p99 %3 ms) proti %4 ms; odchylka od cyklů p99 %5 ms, max. %6 ms; '
        'drift %7 ppm proti tomuto PC; posun %8 s',
    # The connection check: details
    'the controller sent nothing': 'řídicí jednotka nic neposlala',
    "the controller's messages carry no sendPeriod": 'zprávy řídicí jednotky neobsahují sendPeriod',
    '%1: a commanding session would be refused': '%1: relace s řízením by byla odmítnuta',
    "the loop runs at the session's period": 'smyčka běží s periodou relace',
    "the loop follows the session's period (its settings say %1 ms; the filters are sized for the session's)":
        'smyčka se řídí periodou relace (její nastavení uvádí %1 ms; filtry jsou navrženy pro periodu relace)',
    'the session ended after %1 s: %2': 'relace skončila po %1 s: %2',
    'the quality never reached GOOD: the controller would not allow commanding':
        'kvalita nikdy nedosáhla GOOD: řídicí jednotka by řízení nepovolila',
    'reached GOOD after %1 s, then fell below it in %2 states (a commanding session stops on it)':
        'GOOD dosaženo po %1 s, pak kvalita klesla níž (počet stavů: %2; relace s řízením by se tím zastavila)',
    "GOOD or better from %1 s on (the controller's own ramp-up before it)":
        'GOOD nebo lepší od %1 s (předtím vlastní náběh řídicí jednotky)',
    'periods were missed or replies slow (p99.9 limit %1 µs: %2 % of the period)':
        'periody byly vynechány nebo odpovědi pomalé (mez p99.9 %1 µs: %2 % periody)',
    'no period missed; p99.9 below %1 % of the period (%2 µs)':
        'žádná perioda nevynechána; p99.9 pod %1 % periody (%2 µs)',
    "The application entered commanding at %1 s: the check answered with the held position (the interpolator's pose), an overlay of zero.":
        'Aplikace přešla do řízení v %1 s: kontrola odpovídala drženou polohou (polohou interpolátoru), s nulovým překryvem.',
    'Monitoring only: the check sent the monitoring reply.': 'Jen sledování: kontrola posílala odpověď pro sledování.',
    '%1 The robot moved more than %2° (its own application moved it): the figures at rest are not judged':
        '%1 Robot se pohnul o více než %2° (pohnula jím jeho vlastní aplikace): hodnoty v klidu se neposuzují',
    '%1 The robot stood still': '%1 Robot stál v klidu',
    'the robot reported a safety stop': 'robot hlásil bezpečnostní zastavení',
    "the controller's messages did not carry the safety state": 'zprávy řídicí jednotky neobsahovaly bezpečnostní stav',
    'normal operation throughout': 'po celou dobu normální provoz',
    "the controller's messages did not carry the operation mode": 'zprávy řídicí jednotky neobsahovaly provozní režim',
    'the operation mode changed during the check': 'provozní režim se během kontroly změnil',
    "T1: the controller limits the speed to 250 mm/s and the enabling switch must be held; the cell's runs are made for AUT":
        'T1: řídicí jednotka omezuje rychlost na 250 mm/s a musí se držet povolovací tlačítko; běhy buňky jsou určeny pro AUT',
    "T2: test mode at full speed with the enabling switch held; the cell's runs are made for AUT":
        'T2: testovací režim v plné rychlosti s drženým povolovacím tlačítkem; běhy buňky jsou určeny pro AUT',
    "automatic: the cell's runs are made for it": 'automatický: běhy buňky jsou určeny pro něj',
    "the controller's messages did not carry the seven drive states": 'zprávy řídicí jednotky neobsahovaly stavy sedmi pohonů',
    'a drive was not ACTIVE during the check: nothing can move':
        'některý pohon nebyl během kontroly ACTIVE: nic se nemůže pohnout',
    'all seven ACTIVE throughout': 'všech sedm po celou dobu ACTIVE',
    "the controller's messages did not carry the control mode": 'zprávy řídicí jednotky neobsahovaly režim řízení',
    "suitable: the admittance commands joint positions, which position control follows stiffly (the thesis's set-up)":
        'vhodný: admitance přikazuje polohy kloubů a polohové řízení je tuze sleduje (uspořádání z diplomové práce)',
    "suitable: joint positions through the robot's joint springs (also the mode a torque overlay needs); the springs add their compliance to the admittance's":
        'vhodný: polohy kloubů přes kloubové pružiny robota (tento režim potřebuje i překryv momentů); '
        'pružiny přidávají svou poddajnost k poddajnosti admitance',
    "not suitable: a Cartesian spring between the commanded joints and the robot changes the admittance's stiffness":
        'nevhodný: kartézská pružina mezi přikázanými klouby a robotem mění tuhost admitance',
    "no control mode: the application's motion sets none": 'žádný režim řízení: pohyb aplikace žádný nenastavuje',
    "A%1 is within the supervisor's %2° margin (or beyond its limit): the loop would stop at once":
        'A%1 je v rezervě dohledu %2° (nebo za svou mezí): smyčka by se ihned zastavila',
    "A%1 is within %2° of its limit: little room for the cleaning's motion":
        'A%1 je méně než %2° od své meze: málo místa pro pohyb čištění',
    'every joint at least %1° inside its limits': 'každý kloub alespoň %1° uvnitř svých mezí',
    "the controller's messages did not carry the external torques": 'zprávy řídicí jednotky neobsahovaly vnější momenty',
    'not judged: the robot moved during the check': 'neposuzuje se: robot se během kontroly pohnul',
    'above %1 N: the tool file does not describe what is mounted (the cleaning presses 10 N)':
        'více než %1 N: soubor nástroje nepopisuje, co je namontováno (čištění přitlačuje 10 N)',
    "within %1 N of the tool file's weight": 'do %1 N od tíhy podle souboru nástroje',
    "the controller's FRI I/O did not carry the four EStop.* circuits":
        'FRI I/O řídicí jednotky neobsahovalo čtyři obvody EStop.*',
    'an e-stop was active during the check:%1': 'během kontroly bylo aktivní nouzové zastavení:%1',
    'all four circuits released throughout': 'všechny čtyři obvody po celou dobu uvolněny',
    "the controller's FRI I/O did not carry IOBox.Terminals": 'FRI I/O řídicí jednotky neobsahovalo IOBox.Terminals',
    'in %1 states the terminals contradicted the e-stop circuits (%2)':
        'svorky odporovaly obvodům nouzového zastavení (počet stavů: %1; %2)',
    '%1: terminals %2, named circuit %3': '%1: svorky: %2, pojmenovaný obvod: %3',
    'external A': 'externí A',
    'external B': 'externí B',
    'partner': 'partner',
    'open': 'rozpojeno',  # 'closed': 'sepnuto' is in fill_translations.py
    'active': 'aktivní',
    'inactive': 'neaktivní',
    "the brush motor's output was on while nothing was commanded": 'výstup motoru kartáče byl zapnutý, ačkoli nic nebylo přikázáno',
    'the e-stop terminals agree with the circuits; the brush output is off':
        'svorky nouzového zastavení souhlasí s obvody; výstup kartáče je vypnutý',
    "the controller's messages carried no (or too few) timestamps":
        'zprávy řídicí jednotky neobsahovaly žádná (nebo příliš málo) časových razítek',
    '%1 stamps stood or ran back': 'razítka stála nebo běžela zpět (počet: %1)',
    'p99 off the cycles above %1 % of the period': 'odchylka p99 od cyklů nad %1 % periody',
    'worst off the cycles above %1 % of the period': 'největší odchylka od cyklů nad %1 % periody',
    'drift beyond ±%1 ppm': 'drift mimo ±%1 ppm',
    "irregular: %1. The loop's time runs on the controller's cycles (its sequence counter), not on these stamps, but records that use them will be irregular too":
        'nepravidelné: %1. Čas smyčky se řídí cykly řídicí jednotky (jejím pořadovým čítačem), ne těmito razítky, '
        'ale záznamy, které je používají, budou nepravidelné také',
    'regular: p99 within %1 % and worst within %2 % of the period, drift within ±%3 ppm':
        'pravidelné: p99 do %1 % a nejhorší do %2 % periody, drift do ±%3 ppm',
    # The shoe file's own checks (core/shoe/shoe_description.cpp)
    'has both primitives and mesh: give one of them': 'má primitiva i síť: uveďte jen jedno z nich',
    "needs primitives (boxes and ellipsoids) or a mesh (a scan's file)":
        'potřebuje primitiva (kvádry a elipsoidy) nebo síť (soubor skenu)',
    "the shoe must stand within the arm's reach (|xy| ≤ 0.85 m, 0 ≤ z ≤ 1.2 m)":
        'bota musí stát v dosahu paže (|xy| ≤ 0,85 m, 0 ≤ z ≤ 1,2 m)',
    "must be letters, digits, _ or - (the cell's geom is shoe_<name>), got '%1'":
        'smí obsahovat jen písmena, číslice, _ nebo - (geometrie buňky je shoe_<název>), zadáno „%1“',
    "expected box or ellipsoid, got '%1'": 'očekáváno box nebo ellipsoid, zadáno „%1“',
    'must be at most %1 m (metres, not millimetres), got %2':
        'musí být nejvýše %1 m (v metrech, ne v milimetrech), zadáno %2',
    "must lie within %1 m of the shoe's origin (metres, not millimetres)":
        'musí ležet nejvýše %1 m od počátku boty (v metrech, ne v milimetrech)',
    "unknown region '%1' (expected sole, toe, vamp, quarters or heel)":
        'neznámá oblast „%1“ (očekáváno sole, toe, vamp, quarters nebo heel)',
    'expected a list of at least one primitive': 'očekáván seznam s alespoň jedním primitivem',
    "duplicate primitive name '%1' (also %2)": 'opakovaný název primitiva „%1“ (také %2)',
    'leave nothing but the sole to brush: no visible primitive outside the sole region':
        'k čištění by zbyla jen podrážka: mimo oblast podrážky není žádné viditelné primitivum',
}
