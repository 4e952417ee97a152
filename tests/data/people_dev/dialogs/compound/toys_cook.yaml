version: 1
description: "busy cook (user in front): ducks by the teddy, a ball in each bowl, put back, hand-over"
scene: {file: scenes/toys.json}
grounder: auto
policy: pomdp
turns:
  - user: move both ducks next to the teddy
    expect: {after: {next_to: [[4, 8], [5, 8]], unmoved: [8]}}
  - user: then red ball in the black bowl, blue ball in the white one
    expect: {after: {rests_on: [[1, 7], [2, 6]]}}
  - user: whats in the white bowl
    expect: {says: "blue"}
  - user: put the two balls back
    expect: {after: {unmoved: [1, 2]}}
  - user: hand me the teddy then put the green ball where the teddy was
    expect: {after: {moved: [8, 3], held: null, on_table: [3]}}
  - user: red ball in the white bowl, blue ball in the black bowl, then the big duck back where it started
    expect: {after: {rests_on: [[1, 6], [2, 7]], unmoved: [4], held: null}}
