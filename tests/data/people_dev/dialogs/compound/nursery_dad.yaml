version: 1
description: "Voice: dad playing with a toddler, warm and rambling. Teddy on teddy, two balls to two places, what's in the bowl, every duck by the bowl, put one back."
scene: {file: scenes/nursery_front.json}
grounder: auto
policy: pomdp
turns:
  - user: let's sit the little pink teddy on the big brown one, shall we
    expect: {after: {rests_on: [[2, 1]], unmoved: [1, 3, 4, 5, 6, 7, 8, 9]}}
  - user: and now the blue ball goes in the mug and the red one goes in the bowl
    expect: {after: {rests_on: [[7, 9], [8, 6]], unmoved: [9, 6]}}
  - user: what's in the bowl now, robot?
    expect: {says: "red"}
  - user: put every duck next to the bowl
    expect: {after: {next_to: [[3, 6], [4, 6], [5, 6]], on_table: [3, 4, 5], unmoved: [6]}}
  - user: oops, put the orange duck back where it was
    expect: {after: {unmoved: [5], on_table: [5]}}
