version: 1
description: someone dictating by voice builds a tower and arranges things around it (user at the robot's right)
scene: {file: scenes/s9_mixed_right.json}
grounder: auto
policy: pomdp
turns:
  - user: "put the blue block on the red block next to it"
    expect: {places: {object: 5, onto: 4}, after: {rests_on: [[5, 4]], unmoved: [3]}}
  - user: "then put the other red block on top of the blue one"
    expect: {after: {rests_on: [[3, 5], [5, 4]]}}
  - user: "okay what colour is the block at the bottom of that stack"
    expect: {says: "red"}
  - user: "move the white can so it is on the left of the tower"
    expect: {after: {left_of: [[9, 4]], moved: [9], unmoved: [4]}}
  - user: "and the bottle goes to the right of the tower period"
    expect: {after: {right_of: [[2, 4]], moved: [2]}}
  - user: "put both legos in the bowl"
    expect: {after: {rests_on: [[7, 6], [8, 6]]}}
