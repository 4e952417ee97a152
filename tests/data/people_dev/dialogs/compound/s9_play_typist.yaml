version: 1
description: hurried office worker with typos playing with a blue tower and toys (user at the robot's left)
scene: {file: scenes/s9_play_left.json}
grounder: auto
policy: pomdp
turns:
  - user: "put teh green lego on top of the blue tower"
    expect: {places: {object: 7, onto: 4}, after: {rests_on: [[7, 4], [4, 3]]}}
  - user: "now both red legos next to the yelow block"
    expect: {after: {next_to: [[5, 8], [6, 8]], unmoved: [8]}}
  - user: "whats the colour of the block at the very bottom of the tower"
    expect: {says: "blue"}
  - user: "swap the teddy and the green ball"
    expect: {after: {in_front_of: [[10, 9]], moved: [9, 10]}}
  - user: "put the green lego back where it was"
    expect: {places: {object: 7, near: [0.70, 0.08]}}
  - user: "how many blocks in the blue tower now"
    expect: {says: "4"}
