version: 1
description: student at the robot's left bringing two mugs close, swapping bottle and white mug, then putting mugs back
scene: {file: scenes/kitchen_left.json}
grounder: auto
policy: pomdp
turns:
  - user: pick up the blue mug and put it down near me
    expect:
      after: {in_front_of: [[2, 3], [2, 4]], on_table: [2], moved: [2], held: null}
  - user: do the same with the red mug
    expect:
      after: {in_front_of: [[1, 3], [1, 4]], on_table: [1], moved: [1], held: null}
  - user: now swap the bottle and the white mug
    expect:
      after: {right_of: [[8, 3]], in_front_of: [[8, 3]], moved: [3, 8], held: null}
  - user: how many mugs are in front of the bowl?
    expect: {says: "2", after: {in_front_of: [[1, 4], [2, 4]]}}
  - user: alright, put the red and the blue mug back where they were
    expect:
      after: {unmoved: [1, 2], on_table: [1, 2], held: null}
