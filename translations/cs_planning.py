# The cleaning's plan made off the GUI thread (issue 16)
CS = {
    'Planning the strokes…': 'Plánují se tahy…',
    'a plan is being made: wait for it': 'plán se právě připravuje: počkejte na něj',
    'Aborted before it started: %1': 'Přerušeno před začátkem: %1',
}
