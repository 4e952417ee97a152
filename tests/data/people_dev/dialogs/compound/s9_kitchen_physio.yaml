version: 1
description: physiotherapist arranging a table for a patient standing at the robot's left
scene: {file: scenes/s9_kitchen_left.json}
grounder: auto
policy: pomdp
turns:
  - user: "I'd like all three balls in the white bowl, please."
    expect: {after: {rests_on: [[5, 4], [6, 4], [7, 4]], unmoved: [4]}}
  - user: "Now swap the red mug and the green mug, so the red one ends up on my left."
    expect: {after: {left_of: [[1, 2]], right_of: [[3, 2]], unmoved: [2]}}
  - user: "Put the duck next to the black can, and after that hand me the blue mug."
    expect: {after: {next_to: [[8, 9]], moved: [8, 2], unmoved: [9]}}
  - user: "How many balls are in the bowl at the moment?"
    expect: {says: "3"}
  - user: "Could you take the yellow ball out again and put it back where it started?"
    expect: {places: {object: 6, near: [0.50, -0.24]}, after: {rests_on: [[5, 4], [7, 4]]}}
