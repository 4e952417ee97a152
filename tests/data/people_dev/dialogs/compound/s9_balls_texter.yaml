version: 1
description: someone texting in lowercase shorthand, sorting balls and cans (user behind the robot)
scene: {file: scenes/s9_balls_behind.json}
grounder: auto
policy: pomdp
turns:
  - user: "red ones in the bowl, blue one next to the bowl"
    expect: {after: {rests_on: [[2, 1], [4, 1]], next_to: [[3, 1]]}}
  - user: "which is closer to me, the red can or the blue can?"
    expect: {says: "red"}
  - user: "put the purple ball on the right of the blue can"
    expect: {after: {right_of: [[5, 7]], moved: [5], unmoved: [7]}}
  - user: "k now hand me the duck"
    expect: {after: {moved: [8], unmoved: [6]}}
  - user: "blue ball back where it was pls"
    expect: {places: {object: 3, near: [0.52, 0.10]}}
