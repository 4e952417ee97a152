version: 1
description: nursery worker rearranging toys for a toddler, standing at the robot's left
scene: {file: scenes/s9_play_left.json}
grounder: auto
policy: pomdp
turns:
  - user: "Take the top block off the blue tower and put it on the big yellow block, then the next one down on top of it."
    expect: {after: {rests_on: [[4, 8], [3, 4], [2, 1]], unmoved: [1, 8]}}
  - user: "How many blocks are left in the blue tower?"
    expect: {says: "2"}
  - user: "Now pile both red legos on the green lego."
    expect: {after: {moved: [5, 6], unmoved: [7]}}
  - user: "Can you give the teddy to me?"
    expect: {after: {moved: [9]}}
  - user: "And put the green ball next to the big yellow block."
    expect: {after: {next_to: [[10, 8]], moved: [10]}}
