"""Czech texts of issue 16 for what the core reports as data (widgets/run_texts.cpp): why an
experiment, a cleaning or the calibration was refused or ended, an experiment's phases, why a
parameter value is not accepted, and an experiment's start question. Merged by fill_translations.py."""

CS = {
    # Why an activity was refused or ended (core/session/activity_note.hpp)
    'a stop is latched (emergency stop or drives off): release and reset it first':
        'zastavení je zablokováno (nouzové zastavení nebo vypnuté pohony): nejprve je uvolněte a resetujte',
    'a stop is latched (%1): acknowledge it first': 'zastavení je zablokováno (%1): nejprve je potvrďte',
    'no one to confirm it (a move must be confirmed before the robot moves)':
        'není, kdo by to potvrdil (pohyb musí být potvrzen dřív, než se robot pohne)',
    'not confirmed': 'nepotvrzeno',
    'a stop was latched while the question was open: %1': 'během otevřeného dotazu se zablokovalo zastavení: %1',
    'aborted by the operator': 'přerušeno obsluhou',
    'the link ended: %1': 'spojení s robotem skončilo: %1',
    'link ended: %1': 'spojení s robotem skončilo: %1',
    'stopped: %1': 'zastaveno: %1',
    'cannot record: %1': 'nelze nahrávat: %1',
    'recording failed: %1': 'nahrávání selhalo: %1',
    'settings: %1': 'nastavení regulátoru není platné: %1',
    'settings refused: %1': 'regulátor nastavení odmítl: %1',
    'move refused: %1': 'pohyb odmítnut: %1',
    'motion refused: %1': 'pohyb odmítnut: %1',
    'the plan has no strokes': 'plán nemá žádné tahy',
    'the plan was made for another period': 'plán byl vytvořen pro jinou periodu řízení',
    'cleaning settings: %1': 'nastavení čištění není platné: %1',
    'controller: %1': 'regulátor pro čištění není platný: %1',
    'not resumed: %1': 'nepokračovalo se: %1',
    'the shoe was not found where its description has it: %1': 'bota nebyla nalezena tam, kde ji uvádí její popis: %1',
    'ended': 'ukončeno',
    'refused: a stop is latched (%1): acknowledge first': 'odmítnuto: zastavení je zablokováno (%1): nejprve je potvrďte',
    'the move to pose %1: %2': 'přesun do polohy %1: %2',
    'the arm did not come to rest at pose %1': 'rameno se v poloze %1 neustálilo',
    'pose %1 was disturbed in %2 recordings in a row (its force changed by up to %3 N)':
        'poloha %1 byla rušena v %2 záznamech po sobě (síla se změnila až o %3 N)',
    'timed out': 'vypršel časový limit',
    # An experiment's phases (core/experiments/run_phase.hpp)
    'moving to the start pose': 'přesun do výchozí polohy',
    'running': 'probíhá',
    'plots': 'kreslení grafů',
    'motor off': 'motor kartáče vypnut',
    'motor on': 'motor kartáče zapnut',
    'onto the shoe': 'přesun na botu',
    'brushing the shoe': 'kartáčování boty',
    'axis %1': 'osa %1',
    'to %1': 'přesun do %1',
    'push the flange along %1': 'zatlačte na přírubu ve směru %1',
    'case %1, axis %2': 'případ %1, osa %2',
    'T1: move %1': 'trajektorie T1: přesun %1',
    # Why a parameter value is not accepted (core/experiments/parameters.hpp)
    'the parameters file: %1': 'soubor parametrů: %1',
    "expected key=value, got '%1'": 'očekáváno klíč=hodnota, zadáno „%1“',
    'unknown parameter (expected one of: %1)': 'neznámý parametr (očekáván jeden z: %1)',
    'expected one value, not a list': 'očekávána jedna hodnota, ne seznam',
    'expected at least one value': 'očekávána alespoň jedna hodnota',
    'expected a multiple of %1 values, got %2': 'očekáván násobek %1 hodnot, zadáno %2',
    "expected a finite number, got '%1'": 'očekáváno konečné číslo, zadáno „%1“',
    'must be within [%1, %2], got %3': 'musí být v rozsahu %1 až %2, zadáno %3',
    'expected a non-empty text': 'očekáván neprázdný text',
    "expected one of %1, got '%2'": 'očekáváno jedno z %1, zadáno „%2“',
    # An experiment's start question (its plan)
    "Run %1 (thesis %2), moving the robot to its start pose first; the robot moves under the procedure's control.":
        'Spustí se %1 (práce %2): robot se nejprve přesune do výchozí polohy a pak se pohybuje podle procedury.',
    "Run %1 (thesis %2); the robot moves under the procedure's control.":
        'Spustí se %1 (práce %2): robot se pohybuje podle procedury.',
    # The FRI link's description (core/fri/fri_link.hpp: LinkDescription)
    'KUKA FRI client (version to be detected)': 'klient KUKA FRI (verze se teprve zjistí)',
    'KUKA FRI %1 client (detected from %2)': 'klient KUKA FRI %1 (zjištěno z %2)',
    'KUKA FRI %1 client': 'klient KUKA FRI %1',
    '%1 on port %2': '%1 na portu %2',
    ', controller %1 (no session yet)': ', řídicí jednotka %1 (zatím bez relace)',
    ', controller %1': ', řídicí jednotka %1',
    # The connection check's hints (core/check/connection_check.hpp: CheckHint)
    'Start the FRI application on the smartPAD with this PC as its client (IP and port), then check again.':
        'Spusťte na smartPADu aplikaci FRI s tímto počítačem jako klientem (IP adresa a port) a pak kontrolu zopakujte.',
    'Check the FRI configuration (setSendPeriodMilliSec) of the robot application.':
        'Zkontrolujte konfiguraci FRI (setSendPeriodMilliSec) v aplikaci robota.',
    'Set sendPeriod × receiveMultiplier in the robot application to a period the controller settings allow, or correct the settings.':
        'Nastavte v aplikaci robota sendPeriod × receiveMultiplier na periodu, kterou nastavení regulátoru dovoluje, nebo nastavení opravte.',
    "Look at the smartPAD's FRI messages; a session that ends by itself cannot be commanded.":
        'Podívejte se na hlášení FRI na smartPADu; relaci, která sama končí, nelze řídit.',
    "Check the network between this PC and the controller (a direct cable, no switch under load) and this PC's load.":
        'Zkontrolujte síť mezi tímto počítačem a řídicí jednotkou (přímý kabel, žádný vytížený switch) a vytížení tohoto počítače.',
    "Replies were missing: look at this PC's load and the network; run the check again.":
        'Chyběly odpovědi: zkontrolujte vytížení tohoto počítače a síť a spusťte kontrolu znovu.',
    'Run the check on an idle PC, with the real-time priority allowed (ulimit -r), on a direct cable.':
        'Spusťte kontrolu na nevytíženém počítači s povolenou prioritou reálného času (ulimit -r) a na přímém kabelu.',
    'Run the check while the robot application holds its position (positionHold).':
        'Spusťte kontrolu, zatímco aplikace robota drží polohu (positionHold).',
    'Release the stop and acknowledge it on the smartPAD before commanding.':
        'Před řízením zastavení uvolněte a potvrďte je na smartPADu.',
    "Check the robot application's FRI configuration.": 'Zkontrolujte konfiguraci FRI v aplikaci robota.',
    'Keep the mode selector in one position while the cell runs.':
        'Během provozu buňky nechte přepínač režimů v jedné poloze.',
    "Switch to AUT for the cell's runs (T1 is fine for a first careful motion).":
        'Pro provoz buňky přepněte do AUT (pro první opatrný pohyb stačí T1).',
    "Switch the drives on (the robot application's motion enables them) and check again.":
        'Zapněte pohony (zapne je pohyb aplikace robota) a kontrolu zopakujte.',
    'Use positionHold with a PositionControlMode (or JointImpedanceControlMode) in the robot application.':
        'V aplikaci robota použijte positionHold s PositionControlMode (nebo JointImpedanceControlMode).',
    "Move the robot away from the limit on the smartPAD (or with the console's limit recovery).":
        'Odjeďte robotem od meze pomocí smartPADu (nebo funkcí konzole pro návrat od meze).',
    "Start from a pose farther from the limits (the cell's P3).":
        'Začněte z polohy dál od mezí (poloha P3 buňky).',
    'Add EStop.SmartPad, EStop.ExternalA/B and EStop.Partner to the FRI I/O configuration.':
        'Přidejte EStop.SmartPad, EStop.ExternalA/B a EStop.Partner do konfigurace I/O pro FRI.',
    'Release it (or fit the partner jumper plug) and acknowledge on the smartPAD.':
        'Uvolněte je (nebo zasuňte propojku partnera) a potvrďte na smartPADu.',
    'Add IOBox.Terminals to the FRI I/O configuration.': 'Přidejte IOBox.Terminals do konfigurace I/O pro FRI.',
    "Check the I/O box's wiring against io/io-box.yaml of the resources (resources/ in the source tree, /usr/share/capek/ installed).":
        'Zkontrolujte zapojení I/O boxu podle io/io-box.yaml mezi zdroji (resources/ ve zdrojovém stromu, /usr/share/capek/ po instalaci).',
    'Switch the brush output off on the smartPAD.': 'Vypněte na smartPADu výstup kartáče.',
    "Check the controller's time synchronisation (NTP) and its load; compare the smartPAD's FRI jitter.":
        'Zkontrolujte synchronizaci času řídicí jednotky (NTP) a její vytížení; porovnejte s kolísáním FRI na smartPADu.',
    'Check which tool is mounted, or run `capek calibrate --tool %1 --out FILE --robot HOST` and use the calibrated file.':
        'Zkontrolujte, který nástroj je namontován, nebo spusťte `capek calibrate --tool %1 --out FILE --robot HOST` a použijte zkalibrovaný soubor.',
    # What the FRI link refused (core/fri/fri_link.cpp: phrase(LinkRefusals)); counts after a colon
    # or as "N z nich", so that no Czech plural form is needed.
    '1 datagram from %1': '1 datagram z %1',
    '%1 datagrams from %2': 'datagramy z %2: %1',
    '%1 (and other ports)': '%1 (i z dalších portů)',
    'FRI 1.15 or 2.7': 'FRI 1.15 nebo 2.7',
    'none an %1 monitoring message': 'žádný není monitorovací zprávou %1',
    '%1 not an %2 monitoring message': '%1 z nich není monitorovací zprávou %2',
    'all decodable as both 1.15 and 2.7 (none taken)': 'všechny čitelné jako 1.15 i 2.7 (žádný nepřijat)',
    '%1 decodable as both 1.15 and 2.7 (not taken)': '%1 z nich čitelných jako 1.15 i 2.7 (nepřijaty)',
    'all without connectionInfo': 'všechny bez connectionInfo',
    '%1 without connectionInfo': '%1 z nich bez connectionInfo',
    "all IDLE (the controller's FRI session has not started)": 'všechny IDLE (relace FRI řídicí jednotky nezačala)',
    '%1 IDLE before a session': '%1 z nich IDLE před relací',
    'they look like FRI 2.7 (length + CRC-32 framing)': 'vypadají jako FRI 2.7 (rámec s délkou a CRC-32)',
    '%1 of them look like FRI 2.7 (length + CRC-32 framing)': '%1 z nich vypadá jako FRI 2.7 (rámec s délkou a CRC-32)',
    'they decode as FRI 1.15 (bare protobuf, no framing)': 'dekódují se jako FRI 1.15 (čistý protobuf bez rámce)',
    '%1 of them decode as FRI 1.15 (bare protobuf, no framing)':
        '%1 z nich se dekóduje jako FRI 1.15 (čistý protobuf bez rámce)',
    '%1: try --fri %2 or --fri auto': '%1: zkuste --fri %2 nebo --fri auto',
    "%1 refused: not the session's controller %2": '%1 — odmítnuto, nepochází od řídicí jednotky relace %2',
    '%1 refused: not the controller %2': '%1 — odmítnuto, nepochází od řídicí jednotky %2',
    # Lists of a core phrase's parts (core/util/phrase.cpp: listed)
    '%1, %2': '%1, %2',
    '%1; %2': '%1; %2',
    '%1 (%2)': '%1 (%2)',
}
