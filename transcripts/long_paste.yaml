version: 1
description: A paste far longer than an instruction is refused whole; the next turn works.
scene: {file: scenes/blocks_six.json}
grounder: adcg
turns:
  - user: "pick up the red block pick up the red block pick up the red block pick up the red block pick up the red block pick up the red block pick up the red block pick up the red block pick up the red block pick up the red block pick up the red block pick up the red block pick up the red block pick up the red block pick up the red block pick up the red block pick up the red block pick up the red block pick up the red block pick up the red block pick up the red block pick up the red block pick up the red block pick up the red block pick up the red block"
    expect: {refuses: true, says: "characters"}
  - user: pick up the blue block
    expect: {picks: 2}
