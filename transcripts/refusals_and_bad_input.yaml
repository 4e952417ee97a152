version: 1
description: >
  Bad input gets a clear reply and changes nothing: empty line, gibberish, control
  characters, a word no grounder knows, a command while holding something, a put-back
  with an empty hand, a yes out of turn.
scene: {file: scenes/kitchen.json}
grounder: auto
policy: pomdp
turns:
  - user: ""
    expect: {refuses: true, says: "pick up the red block"}
  - user: flurb wizzle glorp
    expect: {refuses: true, says: "didn't understand"}
  - user: "\e[31m\a\0"
    expect: {refuses: true, says: "control characters"}
  - user: pick up the unicorn
    expect: {refuses: true, says: "unicorn"}
  - user: put it back
    expect: {refuses: true, says: "not holding anything"}
  - user: "yes"
    expect: {refuses: true, says: "haven't asked"}
  - user: pick up the red block
    expect: {picks: 6}
  - user: pick up the blue mug
    expect: {refuses: true, says: "already holding"}
  - user: put it back
    expect: {places: {object: 6, near: [0.52, 0.0]}}
