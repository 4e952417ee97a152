version: 1
description: engineer behind the robot stacking legos in a set order, pairing cans with labelled mugs, counting
scene: {file: scenes/desk_behind.json}
grounder: auto
policy: pomdp
turns:
  - user: Stack the three legos with the yellow one on the bottom, then the red one, then the blue one on top.
    expect:
      places: [{object: 8, onto: 7}, {object: 9, onto: 8}]
      after: {rests_on: [[8, 7], [9, 8]], unmoved: [7], held: null}
  - user: Put the coke can next to the dad mug and the sprite next to the mom mug.
    expect:
      after: {next_to: [[3, 1], [4, 2]], moved: [3, 4], unmoved: [1, 2], held: null}
  - user: How many cans are to the left of the lego stack now?
    expect: {says: "1", after: {left_of: [[3, 7]], right_of: [[4, 7]]}}
  - user: Hand me the blue bottle, please.
    expect:
      after: {in_front_of: [[5, 1], [5, 2]], moved: [5]}
