# The core's phrases of the shoe cleaning and the tool calibration (core/clean, core/calibration;
# marked CAPEK_PHRASE): a plan's reasons, the settings' problems, the shoe's fit, the calibration's
# settings check, poses, fit and baseline file. ("cleaning settings: %1" and "the robot is not of the
# iiwa's structure: no analytic IK" have their Czech in cs_texts/cs_phrases already.)
CS = {
    # The cleaning settings (CleaningSettings::validate)
    '%1: must be within %2–%3 %4': '%1: musí být v rozmezí %2–%3 %4',
    'force_limit_n: must be above force_n': 'force_limit_n: musí být větší než force_n',
    'normal_stiffness_n_per_m: force_n / normal_stiffness_n_per_m must reach 3 cm beyond the standoff':
        'normal_stiffness_n_per_m: force_n / normal_stiffness_n_per_m musí sahat 3 cm za odstup od povrchu',
    # The cleaning plan (plan_cleaning); the strokes' and touches' names as Texts::stroke words them
    'across x=%1 mm': 'napříč x = %1 mm',
    'toe front y=%1 mm': 'špička zepředu y = %1 mm',
    'heel back y=%1 mm': 'pata zezadu y = %1 mm',
    'heel back': 'pata zezadu',
    'side +y, behind': 'bok +y, vzadu',
    'side +y, in front': 'bok +y, vpředu',
    'top': 'shora',
    'toe front': 'špička zepředu',
    'side -y': 'bok -y',
    'the shoe has no surface with regions to plan on': 'bota nemá povrch s oblastmi, na kterém by šlo plánovat',
    'the shoe has no upper above its sole': 'bota nemá nad podešví žádný svršek',
    'no configuration reaches it': 'žádná konfigurace ramene na něj nedosáhne',
    'a joint would come within %1° of its limit': 'kloub by se přiblížil ke své mezi na méně než %1°',
    "the arm or the tool's body comes closer to the shoe than %1 mm":
        'rameno nebo tělo nástroje se přiblíží k botě na méně než %1 mm',
    'the arm would change its configuration inside the stroke': 'rameno by uprostřed tahu změnilo konfiguraci',
    "touch '%1': the shoe has no surface there": 'dotyk „%1“: bota tam nemá žádný povrch',
    "touch '%1': %2": 'dotyk „%1“: %2',
    "stroke '%1': %2": 'tah „%1“: %2',
    "no stroke reaches the shoe's upper": 'žádný tah nedosáhne na svršek boty',
    "'touch %1'": 'dotyk „%1“',
    "stroke '%1'": 'tah „%1“',
    '%1: no clear way to it from the touch before': '%1: od předchozího dotyku k němu nevede volná cesta',
    '%1: no clear way to it from the stroke before': '%1: od předchozího tahu k němu nevede volná cesta',
    '%1: no clear way up from its start': '%1: z jeho začátku nevede volná cesta nahoru',
    '%1: no clear way down to it from above': '%1: shora k němu nevede volná cesta dolů',
    'the plan has no shoe to plan again': 'plán nemá botu, pro kterou by šel naplánovat znovu',
    # Finding the shoe by touching it (clean/shoe_locating.cpp, clean/cleaning_run.cpp)
    'only %1 touches found the shoe (4 are needed)': 'počet dotyků, které botu našly: jen %1 (potřeba jsou 4)',
    "touch %1 is %2 mm from the shoe's surface as fitted (more than %3 mm): the shoe is not the one described, or something else was touched":
        'dotyk %1 je %2 mm od proloženého povrchu boty (víc než %3 mm): bota není ta popsaná, nebo se dotyk '
        'trefil do něčeho jiného',
    '%1%2': '%1%2',
    'the shoe found %1, %2, %3 mm and %4° from where expected (fit %5 mm RMS)':
        'bota nalezena %1, %2, %3 mm a %4° od očekávané polohy (proložení %5 mm RMS)',
    '%1, where it cannot be brushed: %2': '%1, kde ji nelze vykartáčovat: %2',
    "its strokes differ from the plan's": 'její tahy se liší od tahů plánu',
    # The tool calibration (core/calibration)
    'neither the brush off nor on: nothing to record': 'kartáč ani vypnutý, ani zapnutý: není co zaznamenat',
    'the brush on without a tool: the motor is not mounted': 'kartáč zapnutý bez nástroje: motor není namontován',
    "the brush on alone needs a baseline: without a motor-off run the motor's switch-on shift cannot be told from the arm's offset (record the brush off and on, or give a baseline)":
        'jen se zapnutým kartáčem je potřeba referenční měření: bez běhu s vypnutým motorem nelze posun po zapnutí '
        'motoru odlišit od offsetu ramene (zaznamenejte kartáč vypnutý i zapnutý, nebo zadejte referenční měření)',
    'at least 6 poses are needed, got %1': 'je potřeba alespoň 6 poloh, zadáno: %1',
    'only %1 orientations are reachable at the calibration point':
        'počet orientací dosažitelných v kalibračním bodě: jen %1',
    'the reachable orientations make a badly conditioned set (condition number %1)':
        'dosažitelné orientace tvoří špatně podmíněnou sadu (číslo podmíněnosti %1)',
    'a recorded pose holds a value that is not a number': 'zaznamenaná poloha obsahuje hodnotu, která není číslo',
    "the poses are too alike to separate the unknowns (condition number %1, at most %2): spread the flange's orientations more":
        'polohy jsou si příliš podobné, neznámé nelze oddělit (číslo podmíněnosti %1, nejvýše %2): rozložte '
        'orientace příruby více',
    'the fitted mass is %1 kg: no tool, or the wrench is wrong':
        'proložená hmotnost je %1 kg: chybí nástroj, nebo je chybný silový vektor',
    "the tool's mass less the baseline's is %1 kg": 'hmotnost nástroje po odečtení referenčního měření je %1 kg',
    # The baseline file (calibration_baseline.cpp); key names stay as they are
    '%1: cannot be read': '%1: nelze přečíst',
    '%1: format: expected "capek-calibration-baseline" (written by capek calibrate --mount none)':
        '%1: format: očekáváno „capek-calibration-baseline“ (zapisuje ho capek calibrate --mount none)',
    '%1: %2: expected a number': '%1: %2: očekáváno číslo',
    '%1: %2: expected %3 numbers': '%1: %2: očekávaný počet čísel: %3',
    '%1: %2: expected a list of joint vectors': '%1: %2: očekáván seznam vektorů kloubů',
    'recorded at %1 poses, this run plans %2 (--poses)':
        'počet poloh referenčního měření: %1, tento běh jich plánuje: %2 (--poses)',
    'recorded at other poses (pose %1 differs): run the baseline from the same start pose with the same --poses':
        'zaznamenáno v jiných polohách (poloha %1 se liší): spusťte referenční měření ze stejné výchozí polohy se '
        'stejným --poses',
}
