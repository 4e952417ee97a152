version: 1
description: >
  The user stands at the robot's left side: their left is the robot's forward (+x);
  "your right" is the robot's own right.
scene: {file: scenes/blocks_left.json}
grounder: adcg
policy: pomdp
turns:
  - user: pick up the block on my left
    expect: {picks: 3}
  - user: put it back
    expect: {places: {object: 3, near: [0.65, 0.0]}}
  - user: pick up the block on your right
    expect: {picks: 2}
  - user: put it down
  - user: pick up the block to the robot's left
    expect: {picks: 1}
