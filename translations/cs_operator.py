# The console's own states, controls and layout (issue 16): the banner, the status bar, Quit,
# the dock titles, the calibration result's guidance.
CS = {
    'Safety': 'Bezpečnost',
    'Stiffness': 'Tuhost',
    'Experiments': 'Experimenty',
    'Cleaning': 'Čištění',
    'Session t = %1 s': 'Relace t = %1 s',
    "The console session's clock; a console recording's t_s column is the same clock":
        'Hodiny relace konzole; sloupec t_s záznamu z konzole běží podle týchž hodin',
    '● REC %1': '● ZÁZNAM %1',
    '● Recording to %1 — %2, %3 samples, %4 dropped': '● Záznam do %1 — %2, %3 vzorků, %4 ztracených',
    'WAITING FOR CONFIRMATION: %1': 'ČEKÁ SE NA POTVRZENÍ: %1',
    'Nothing new starts until you answer the question; what runs goes on meanwhile':
        'Dokud na otázku neodpovíte, nic nového se nespustí; co běží, běží dál',
    'A question is open: %1': 'Otevřená otázka: %1',
    'RUNNING — moving to %1, %2 s left': 'CHOD — přesun do %1, zbývá %2 s',
    'RUNNING — tool calibration in progress': 'CHOD — probíhá kalibrace nástroje',
    'Software stop (Esc) stops the arm where it is': 'Softwarové zastavení (Esc) zastaví rameno, kde je',
    'Quit Capek Console?': 'Ukončit Capek Console?',
    'Quitting now: %1. The arm holds where it is when the console ends.\n\nQuit anyway?':
        'Ukončení teď: %1. Po ukončení konzole rameno zůstane stát, kde je.\n\nPřesto ukončit?',
    'the recording to %1 is stopped': 'záznam do %1 se zastaví',
    'the experiment is aborted': 'experiment se přeruší',
    'the tool calibration is aborted': 'kalibrace nástroje se přeruší',
    'the shoe cleaning is aborted': 'čištění boty se přeruší',
    '%1 by %2': '%1 o %2',
    'kg': 'kg',
    'mm': 'mm',
    'N': 'N',
    'N·m': 'N·m',
    'Changed by %1 (it matters from %2 %3): check the tool before applying it':
        'Změna o %1 (podstatná od %2 %3): před použitím nástroj zkontrolujte',
    'No difference that matters against the current tool file (mass within %1 kg, centre of mass within %2 mm, offsets within %3 N and %4 N·m).':
        'Proti současnému souboru nástroje žádný podstatný rozdíl (hmotnost do %1 kg, těžiště do %2 mm, offsety do %3 N a %4 N·m).',
    "Differences that matter (highlighted): %1. Check the tool's mounting before applying it.":
        'Podstatné rozdíly (zvýrazněné): %1. Před použitím zkontrolujte upevnění nástroje.',
    'Saved the tool file to %1 and the report to %2': 'Soubor nástroje uložen do %1 a zpráva do %2',
    '%1 saved, but the report %2 cannot be written': '%1 uložen, ale zprávu %2 nelze zapsat',
    'PAUSED — the plots stand still at t = %1 s while the robot runs on; Resume follows it live':
        'POZASTAVENO — grafy stojí na t = %1 s, robot ale běží dál; Pokračovat je opět ukáže živě',
    'How hard the tool resists being pushed on this axis (robust mode): lower is softer':
        'Jak silně se nástroj brání zatlačení v této ose (robustní režim): nižší je poddajnější',
    "The joint's position gain in the thesis's regulator (thesis mode): higher follows the force faster":
        'Polohové zesílení kloubu v regulátoru z práce (režim práce): vyšší sleduje sílu rychleji',
    "The admittance's virtual mass on this axis (robust mode): lower reacts faster":
        'Virtuální hmotnost admitance v této ose (robustní režim): nižší reaguje rychleji',
    'The damping ratio on this axis (robust mode): 1 settles without overshoot':
        'Poměrný útlum v této ose (robustní režim): 1 se ustálí bez překmitu',
    'The force or torque the tool is held at on this axis': 'Síla nebo moment, na kterém je nástroj v této ose držen',
    "thesis: the thesis's joint P regulator; robust: the Cartesian admittance, stable at any stiffness":
        'práce: P regulátor kloubů z bakalářské práce; robustní: kartézská admitance, stabilní při jakékoli tuhosti',
    'Send these settings to the control loop, which takes them at its next cycle':
        'Pošle toto nastavení řídicí smyčce, která ho převezme v příštím cyklu',
    'Back to the settings the loop runs with': 'Zpět na nastavení, se kterým smyčka běží',
    'Read settings from a YAML file into the editor; nothing is applied until Apply':
        'Načte nastavení ze souboru YAML do editoru; nic se nepoužije, dokud nestisknete Použít',
    "Write the editor's settings to a YAML file": 'Zapíše nastavení z editoru do souboru YAML',
    'Waiting for confirmation…': 'Čeká na potvrzení…',
    "RUNNING — planning the shoe's strokes (nothing moves yet)": 'BĚŽÍ — plánují se tahy po botě (zatím se nic nepohne)',
    'The cleaning asks before anything moves; Software stop (Esc) stops it':
        'Čištění se zeptá, než se cokoli pohne; softwarové zastavení (Esc) ho zastaví',
    'Calibration completed': 'Kalibrace dokončena',
    'Calibration not completed': 'Kalibrace nedokončena',
    'Not completed: %1. The robot holds where it is.': 'Nedokončeno: %1. Robot stojí na místě.',
    'the built-in shoe': 'vestavěná',
    'built-in': 'vestavěná',
}
