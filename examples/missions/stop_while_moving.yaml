# A stop 1.5 s into a drive: the drive ends `stopped`, braked to rest; the queue is cleared.
name: stop_while_moving
scene: home            # a built-in scene name or a path relative to this file
robot: humanoid
tick_rate: 100         # Hz
steps:
  - command: "go to the bedroom"
    expect: stopped    # succeeded | failed | rejected | stopped | clarify | unsupported
  - command: "go to the kitchen"      # queued behind the drive, cleared by the stop
    after: 0.5         # sim seconds after the previous command started (default: after it ends)
    expect: stopped
    expect_message: cleared
  - command: "stop"
    after: 1.0
    expect: stopped
  - wait: 1.0
  - command: "go to the living room"  # the executive is ready for the next command
    expect: succeeded
    timeout: 60        # sim seconds
