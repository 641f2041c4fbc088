# Verb frames: which verbs (lemma phrases) evoke which frame, and how the interpreter reads them.
#
# A frame is one kind of event (named after the semantic frames of frame semantics: Motion,
# Bringing, Taking, Placing, Locating, ...). Each frame has senses; a sense is the verb class the
# parser gives the clause, and each verb class has one interpretation routine in interpret.py
# (listed under `routine`). Adding a verb is one line here and a test in
# tests/data/commands.yaml. Keys are lemma phrases: "picking up" and "picked up" are `pick up`.
#
# Optional per-sense keys, read by the routines:
#   approach: true   the robot goes to the person first (meet, introduce yourself to)
#   text: ...        what a greeting says
#   serial: true     the verb only leads into the next one ("go get the cup" = get the cup)
frames:
  Motion:                       # go somewhere, or move relative to where the robot is
    move: {routine: move, verbs: [go, move, navigate, walk, drive, head, travel, approach, enter,
           get to, make your way, go over, head over, go back, head back, move back, walk back,
           drive back, get closer, move closer, go closer, reach, arrive, arrive at, get over,
           move over, walk over, go into, get into, roll, go inside, get in, move on to,
           head to, head towards, navigate to, proceed to, get yourself to, drive over, go out to,
           patrol, shuttle]}
    proceed: {routine: move, verbs: [proceed]}
    come: {routine: move, verbs: [come, come back, come over, come closer, come here]}
    step: {routine: move, verbs: [step, step back]}
    back: {routine: move, verbs: [back up, back off, back away, reverse]}
    hurry: {routine: move, verbs: [hurry, rush, hurry up]}
    return: {routine: return, verbs: [return]}
    exit: {routine: exit, verbs: [get out, exit, move out, step out, back out, get out of here, come out,
           leave the room]}
  Change_direction:             # turn on the spot
    turn: {routine: turn, verbs: [turn, rotate, spin, turn around, spin around, turn round, veer,
           swivel, pivot, face about]}
  Taking:                       # take hold of something
    grasp: {routine: grasp, verbs: [pick up, pick, grab, grasp, lift, collect, hold, take hold of,
            grab hold of, catch, lift up, snatch, seize, pick out, take out, get hold of, keep,
            keep hold of]}
    take: {routine: grasp, verbs: [take]}
    get: {routine: grasp, verbs: [get, obtain]}
    fetch: {routine: grasp, verbs: [fetch, retrieve]}
    carry: {routine: grasp, verbs: [carry]}
  Placing:                      # put something somewhere (or down, here)
    place: {routine: place, verbs: [put, place, set, drop, leave, lay, deposit, put down, set down,
            lay down, drop off, put back, place back, set back, put away, hang, hang up, store,
            stow, stow away, throw away, throw out, dispose of, discard, put inside, insert,
            get rid of]}
    release: {routine: place, verbs: [let go, let go of, release]}
  Bringing:                     # take something to someone or somewhere
    bring: {routine: bring, verbs: [bring, deliver, bring back, take back]}
    give: {routine: bring, verbs: [give, hand, pass, hand over, offer]}
  Guiding:                      # go somewhere with a person
    escort: {routine: escort, verbs: [guide, escort, lead, show the way, take along]}
  Telling:                      # say something, to someone
    say: {routine: say, roles: {goal: [person]},
          verbs: [say, announce, pronounce, utter, shout, whisper, repeat after me]}
    speak: {routine: say, roles: {goal: [person]}, verbs: [speak, talk]}
    tell: {routine: tell, verbs: [tell, inform, let know, remind, notify]}
    ask: {routine: ask, verbs: [ask]}
    let: {routine: let, verbs: [let]}
  Greeting:                     # greet a person; meeting or introducing goes to them first
    greet: {routine: greet, text: hello, verbs: [greet, salute, wave to, wave at, welcome]}
    meet: {routine: greet, text: hello, approach: true, verbs: [meet, go meet, go greet, go and meet,
           meet with, get acquainted with]}
    introduce: {routine: greet, text: "hello, I am your robot", approach: true,
                verbs: [introduce yourself to, present yourself to, introduce yourself]}
    thank: {routine: greet, text: thank you, verbs: [thank]}
  Locating:                     # find something or someone
    identify: {routine: identify, verbs: [find, locate, look for, search for, identify, spot, seek,
               look around for, check for, look out for, search around for, find out where,
               hunt for, track down, detect, recognize, recognise, keep look for, keep look,
               keep search for, keep search, continue look for, keep try to find]}
    search: {routine: identify, verbs: [search, explore]}
    show: {routine: identify, verbs: [show, show me, point out]}
    see: {routine: identify, verbs: [see, do you see, did you see, can you see]}
  Inspecting:                   # look at something already known
    inspect: {routine: identify, verbs: [look at, check, inspect, examine, verify, check on,
              have a look at, take a look at, observe, scan, check out]}
    count: {routine: identify, verbs: [count]}
    list: {routine: answer, verbs: [list, enumerate, name all]}   # "list the objects on the desk"
  Following:                    # go after a person
    follow: {routine: follow, verbs: [follow, accompany, come after, come with, go with, walk with,
             stay with, keep up with, stay close to, stick with, shadow, follow behind, walk behind,
             tag along with, go after, trail, keep follow]}
  Repeating:                    # do the last command again
    again: {routine: again, verbs: [repeat, redo, repeat that, do that again, do it again]}
  Stopping:                     # control of the running command
    stop: {routine: control, verbs: [stop, halt, freeze, cease, abort, stand still, stay still,
           stay put, keep still, hold still, emergency stop, e - stop, estop, whoa]}
    stay: {routine: control, verbs: [stay]}
    pause: {routine: control, verbs: [pause, wait, hold on, hang on]}
    resume: {routine: resume, verbs: [resume, continue, go on, carry on, keep go, go ahead]}
    cancel: {routine: control, verbs: [cancel, cancel that, never mind, nevermind, forget it,
             forget that, scratch that]}

# What a frame's noun phrases refer to (the REPL's tab completion offers only these): `theme`, the
# first noun phrase after the verb, and `goal`, the one after a preposition (to, on, in, at ...).
# Kinds: object, person, place (any place), room, furniture, area. A sense may set its own `roles`
# (what "say" is followed by is free text, not a name).
roles:
  Motion: {theme: [place, person]}
  Taking: {theme: [object], goal: [place]}
  Placing: {theme: [object], goal: [furniture, room]}
  Bringing: {theme: [object, person], goal: [person, place]}
  Guiding: {theme: [person], goal: [place]}
  Telling: {theme: [person]}
  Greeting: {theme: [person]}
  Locating: {theme: [object, person], goal: [place]}
  Inspecting: {theme: [object, person, place], goal: [place]}
  Following: {theme: [person], goal: [place]}
