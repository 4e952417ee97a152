version: 1
description: >
  Moves whose destination only the grounder reads (issue 13): two spaces right of a block (touching
  plus a centimetre, then one block's width on), one block toward the user from where the held block
  was, 5 cm left of the mug (laid from the mug's side), a table corner, and "under", which the robot
  says it cannot do. The user stands in front: their right is the robot's left (+y), toward them is +x.
scene: {file: scenes/moves_table.json}
grounder: adcg
policy: pomdp
turns:
  - user: move the red block two spaces right of the blue block
    expect: {places: {object: 1, near: [0.45, 0.16]}, says: "two spaces right of the blue block"}
  - user: pick up the green block
    expect: {picks: 3}
  - user: slide it one block toward me
    expect: {places: {object: 3, near: [0.65, 0.15]}, says: "one block toward me"}
  - user: put the blue block 5 cm left of the mug
    expect: {places: {object: 2, near: [0.60, -0.245]}}
  - user: put the red block under the mug
    expect: {refuses: true, says: "under the mug"}
  - user: shift the red block to the back left corner
    expect: {places: {object: 1, near: [0.35, -0.30]}, says: "back left corner"}
