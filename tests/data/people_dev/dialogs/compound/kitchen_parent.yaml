version: 1
description: busy parent at the robot's left swapping mugs and moving things out of the way and back
scene: {file: scenes/kitchen_left.json}
grounder: auto
policy: pomdp
turns:
  - user: swap the red mug and the white one
    expect:
      after: {in_front_of: [[1, 3]], moved: [1, 3], unmoved: [2, 4], held: null}
  - user: put all the balls in front of the bowl
    expect:
      after: {in_front_of: [[5, 4], [6, 4]], on_table: [5, 6], moved: [5, 6], held: null}
  - user: move the can and the bottle behind the blue mug, quick
    expect:
      after: {behind: [[7, 2], [8, 2]], moved: [7, 8], unmoved: [2], held: null}
  - user: ok put both of them back where they were
    expect:
      after: {unmoved: [7, 8], on_table: [7, 8], held: null}
