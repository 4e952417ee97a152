version: 1
description: >
  A failed step stops the plan: the robot says what was done and what failed, the finished
  steps stay, and the hand is empty; undo then takes back the finished step.
scene: {file: scenes/kitchen.json}
grounder: auto
policy: pomdp
turns:
  - user: put the green block on the red block, then put the blue mug on the duck
    expect: {says: ["Then I stopped", "1 of 2 moves"], after: {rests_on: [[5, 6]], unmoved: [2, 3], held: null}}
  - user: undo
    expect: {after: {unmoved: [5, 6], held: null}}
