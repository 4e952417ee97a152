version: 1
description: polite elderly man gathers balls into the bowl and swaps cans (user behind the robot)
scene: {file: scenes/s9_balls_behind.json}
grounder: auto
policy: pomdp
turns:
  - user: "Would you put both of the red balls into the green bowl for me"
    expect: {after: {rests_on: [[2, 1], [4, 1]], unmoved: [3, 5]}}
  - user: "And the blue ball as well, thank you"
    expect: {after: {rests_on: [[3, 1]]}}
  - user: "How many balls are left outside the bowl now?"
    expect: {says: "1"}
  - user: "Now put the little duck beside the red can"
    expect: {after: {next_to: [[8, 6]], moved: [8]}}
  - user: "Then swap the two cans round, if you would"
    expect: {after: {in_front_of: [[7, 6]], moved: [6, 7]}}
