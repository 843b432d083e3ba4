# The core's phrases (CAPEK_PHRASE) of the FRI link, the recorder and the experiments' checks
# (issue 16): the link's end reasons and errors, the period refusal, the recorder's errors. The
# system's error texts (strerror), paths, ports and key names inside them stay as they are.
CS = {
    # The FRI link's end reasons and socket errors (core/fri/fri_link.cpp, udp_socket.cpp)
    'FRI: %1': 'FRI: %1',
    'socket: %1': 'socket: %1',
    'cannot bind %1: %2': 'nelze obsadit %1: %2',
    'nothing arrived on port %1': 'na port %1 nic nepřišlo',
    'FRI: no monitoring message within %1 s': 'FRI: do %1 s nepřišla žádná monitorovací zpráva',
    'FRI: no monitoring message within %1 s: %2': 'FRI: do %1 s nepřišla žádná monitorovací zpráva: %2',
    'FRI: no monitoring message for %1 periods (link lost)':
        'FRI: žádná monitorovací zpráva (počet period: %1, spojení ztraceno)',
    'FRI: no monitoring message for %1 periods (link lost); since the last one: %2':
        'FRI: žádná monitorovací zpráva (počet period: %1, spojení ztraceno); od poslední: %2',
    'FRI: receive failed': 'FRI: příjem selhal',
    'FRI: the controller ended the session (IDLE)': 'FRI: řídicí jednotka ukončila relaci (IDLE)',
    'FRI: link stopped': 'FRI: spojení zastaveno',
    # The session's period against the loop's (core/fri/fri_link.cpp, fri_session.cpp)
    "the robot's FRI period is %1 ms, the loop's %2 ms": 'perioda FRI robota je %1 ms, perioda smyčky %2 ms',
    "the robot's FRI period is %1 ms, at which the controller settings are not valid: %2":
        'perioda FRI robota je %1 ms a nastavení regulátoru při ní není platné: %2',
    # The recorder and its CSV writer (core/record/recorder.cpp, csv_sample_writer.cpp)
    "already recording to '%1'": "už se nahrává do '%1'",
    "cannot create directory '%1': %2": "nelze vytvořit složku '%1': %2",
    "cannot create '%1': %2": "nelze vytvořit '%1': %2",
    'cannot start the recorder thread: %1': 'nelze spustit vlákno záznamu: %1',
    "cannot write '%1': %2": "nelze zapsat '%1': %2",
    "cannot sync '%1': %2": "nelze synchronizovat '%1' na disk: %2",
    "cannot close '%1': %2": "nelze zavřít '%1': %2",
    'no output stream': 'chybí výstupní proud',
    'cannot create': 'nelze vytvořit',
    'write after close': 'zápis po zavření',
    'write failed': 'zápis selhal',
    'flush failed': 'vyprázdnění vyrovnávací paměti selhalo',
    'close failed': 'zavření selhalo',
    '%1: %2': '%1: %2',
    # The start options' HOST[:PORT] and --fri (core/fri: parse_endpoint, parse_client_version)
    "expected HOST[:PORT] with a port in 1–65535, got '%1'": 'očekáváno HOST[:PORT] s portem 1–65535, zadáno „%1“',
    "expected HOST[:PORT], got '%1'": 'očekáváno HOST[:PORT], zadáno „%1“',
    "cannot resolve host '%1' to an IPv4 address": 'název počítače „%1“ nelze přeložit na adresu IPv4',
    "expected auto, 1.14, 1.15, 1.16 or 2.7, got '%1'": 'očekáváno auto, 1.14, 1.15, 1.16 nebo 2.7, zadáno „%1“',
    "%1 '%2'": "%1 '%2'",
    "%1 '%2': %3": "%1 '%2': %3",
    # The experiments' own checks (core/experiments/joint_step.cpp)
    'step_rad: %1 rad on A%2 is above v_max·T = %3 rad at a period of %4 ms (%5 rad/s)':
        'step_rad: %1 rad na A%2 je víc než v_max·T = %3 rad při periodě %4 ms (%5 rad/s)',
}
