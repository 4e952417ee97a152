version: 1
description: busy parent tidying the tower down next to the mug, a swap, a hand-over and a small stack
scene: {file: scenes/numbers_front.json}
grounder: auto
policy: pomdp
turns:
  - user: grab the pink one off the top of the tower and put it next to the mug
    expect:
      after: {next_to: [[9, 10]], on_table: [9], rests_on: [[8, 7]], held: null}
  - user: same thing with the purple one
    expect:
      after: {next_to: [[8, 10]], on_table: [8, 9], held: null}
  - user: swap 1 and 6 pls
    expect:
      after: {right_of: [[1, 6], [1, 5]], left_of: [[6, 2]], moved: [1, 6], unmoved: [2, 3, 4, 5], held: null}
  - user: ok now hand me block 3
    expect:
      after: {moved: [3], in_front_of: [[3, 2], [3, 4]], unmoved: [2, 4, 5]}
  - user: put 2 and then 4 on the black one
    expect:
      places: [{object: 2, onto: 7}, {object: 4, onto: 2}]
      after: {rests_on: [[2, 7], [4, 2]], held: null}
