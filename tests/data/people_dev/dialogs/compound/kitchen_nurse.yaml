version: 1
description: "Voice: tired night-shift nurse, clipped. Ball into a mug, where-is question, carry the mug, do the same, closest question, put it back."
scene: {file: scenes/kitchen_behind.json}
grounder: auto
policy: pomdp
turns:
  - user: take the orange ball and drop it in the black mug
    expect: {after: {rests_on: [[8, 2]], unmoved: [2, 1, 3]}}
  - user: where's the orange ball now?
    expect: {says: "mug"}
  - user: then move that mug over next to the green bottle
    expect: {after: {next_to: [[2, 6]], moved: [2], unmoved: [6, 1, 3]}}
  - user: do the same with the white mug
    expect: {after: {next_to: [[1, 6]], on_table: [1], moved: [1], unmoved: [3, 6]}}
  - user: which mug's closest to me
    expect: {says: "green"}
  - user: put the white mug back
    expect: {after: {unmoved: [1], on_table: [1]}}
