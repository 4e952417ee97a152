version: 1
description: "Voice: gamer kid, slang. All ducks into the bowl, teddies side by side near the user, count, ball behind the mug, undo."
scene: {file: scenes/nursery_front.json}
grounder: auto
policy: pomdp
turns:
  - user: yeet all the ducks into the green bowl
    expect: {after: {rests_on: [[3, 6], [4, 6], [5, 6]], unmoved: [1, 2, 6, 7, 8, 9]}}
  - user: now put both teddies side by side, close to me
    expect: {after: {next_to: [[1, 2]], in_front_of: [[1, 9], [2, 9]], on_table: [1, 2], unmoved: [9]}}
  - user: how many ducks in the bowl
    expect: {says: "3"}
  - user: put the red ball on the far side of the mug
    expect: {after: {behind: [[8, 9]], on_table: [8], moved: [8], unmoved: [9]}}
  - user: undo
    expect: {after: {unmoved: [8], on_table: [8]}}
