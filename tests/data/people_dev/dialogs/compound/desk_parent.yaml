version: 1
description: busy parent behind the robot lining legos up, swapping the labelled mugs and back, grabbing both cans
scene: {file: scenes/desk_behind.json}
grounder: auto
policy: pomdp
turns:
  - user: line the legos up behind the two cans
    expect:
      after: {behind: [[7, 3], [8, 3], [9, 3], [7, 4], [8, 4], [9, 4]], on_table: [7, 8, 9], held: null}
  - user: then swap the mom and dad mugs
    expect:
      after: {left_of: [[2, 1]], moved: [1, 2], held: null}
  - user: nope, put them back how they were
    expect:
      after: {unmoved: [1, 2], left_of: [[1, 2]], held: null}
  - user: give me the coke and the sprite
    expect:
      after: {in_front_of: [[3, 1], [3, 2], [4, 1], [4, 2]], moved: [3, 4]}
