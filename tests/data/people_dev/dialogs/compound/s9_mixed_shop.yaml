version: 1
description: shop assistant tidying a mixed display, standing at the robot's right
scene: {file: scenes/s9_mixed_right.json}
grounder: auto
policy: pomdp
turns:
  - user: "Right, let's tidy up - both red blocks go in the blue bowl."
    expect: {after: {rests_on: [[3, 6], [4, 6]], unmoved: [5]}}
  - user: "And the two lego bricks: stack the green one on the yellow one."
    expect: {places: {object: 8, onto: 7}, after: {rests_on: [[8, 7]]}}
  - user: "Hand me the can, would you?"
    expect: {after: {moved: [9], unmoved: [2, 1]}}
  - user: "Pop the teddy down next to the bottle."
    expect: {after: {next_to: [[1, 2]], moved: [1]}}
  - user: "So how many things are in the bowl now?"
    expect: {says: "2"}
