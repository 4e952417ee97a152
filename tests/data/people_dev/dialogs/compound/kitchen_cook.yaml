version: 1
description: "busy cook on a crowded counter (user behind the robot): balls in bowl, hand-over, swap, undo, two-step"
scene: {file: scenes/kitchen.json}
grounder: auto
policy: pomdp
turns:
  - user: both balls in the bowl, quick
    expect: {after: {rests_on: [[6, 5], [7, 5]]}}
  - user: grab the teddy next to the white mug and hand it to me
    expect: {after: {moved: [3], held: null, in_front_of: [[3, 1]], unmoved: [8]}}
  - user: swap the red mug and the blue bottle
    expect: {after: {moved: [4, 9], in_front_of: [[4, 1]], behind: [[9, 1]]}}
  - user: nope, undo
    expect: {after: {unmoved: [4, 9]}}
  - user: blue bottle next to the green bottle, then the pink teddy where the blue bottle was
    expect: {after: {next_to: [[9, 2]], moved: [9, 8], in_front_of: [[8, 4]], held: null}}
