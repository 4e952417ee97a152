version: 1
description: non-native speaker groups things by the duck and fills the bowl (user at the robot's left)
scene: {file: scenes/s9_kitchen_left.json}
grounder: auto
policy: pomdp
turns:
  - user: "please you take the red mug and you put him near of the duck"
    expect: {after: {next_to: [[1, 8]], moved: [1], unmoved: [8]}}
  - user: "after, the orange ball also near the duck"
    expect: {after: {next_to: [[5, 8]], moved: [5]}}
  - user: "now the ball red and the ball yellow, both inside the bowl"
    expect: {after: {rests_on: [[7, 4], [6, 4]]}}
  - user: "how many ball stay outside of the bowl?"
    expect: {says: "1"}
  - user: "is ok. the red mug, put back in his place"
    expect: {places: {object: 1, near: [0.40, 0.20]}}
