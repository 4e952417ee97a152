version: 1
description: student at the robot's right moving legos and balls around the teddy, then fetching and returning the ducks
scene: {file: scenes/toys_right.json}
grounder: auto
policy: pomdp
turns:
  - user: put both legos behind the bowl
    expect:
      after: {behind: [[8, 4], [9, 4]], on_table: [8, 9], moved: [8, 9], unmoved: [4], held: null}
  - user: next, red ball into the bowl, then the blue ball on the teddy's left
    expect:
      after: {rests_on: [[5, 4]], left_of: [[6, 1]], on_table: [6], moved: [5, 6], unmoved: [1], held: null}
  - user: do the same with the green ball
    expect:
      after: {left_of: [[7, 1]], on_table: [7], moved: [7], unmoved: [1], held: null}
  - user: can you give me both ducks
    expect:
      after: {in_front_of: [[2, 4], [3, 4]], moved: [2, 3]}
  - user: thanks, now put the yellow duck back where it was and the white one right next to it
    expect:
      after: {unmoved: [2], next_to: [[3, 2]], on_table: [2, 3], held: null}
