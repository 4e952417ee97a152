version: 1
description: "busy cook behind the robot, labelled cans and mugs: swap, two moves, put back, line up, count"
scene: {file: scenes/labels.json}
grounder: auto
policy: pomdp
turns:
  - user: swap coke and sprite
    expect: {after: {moved: [1, 2], left_of: [[2, 1]]}}
  - user: dad mug next to mom, then the 7 can next to the 12
    expect: {after: {next_to: [[3, 4], [5, 6]], moved: [3, 5], unmoved: [4, 6]}}
  - user: put it back
    expect: {after: {unmoved: [5]}}
  - user: line both mugs up along the front
    expect: {after: {in_front_of: [[3, 1], [4, 1], [3, 2], [4, 2]], moved: [3, 4]}}
  - user: how many cans are on the right side
    expect: {says: "2"}
