version: 1
description: "a child at the robot's right side playing with legos, a mug and a teddy"
scene: {file: scenes/legos.json}
grounder: auto
policy: pomdp
turns:
  - user: put the blue lego on the left red one and the yellow one on the other red one
    expect: {after: {rests_on: [[3, 1], [4, 2]], unmoved: [1, 2]}}
  - user: whats under the top green lego
    expect: {says: "green"}
  - user: take the top green one off and give it to me
    expect: {after: {moved: [6], on_table: [6], held: null, in_front_of: [[6, 5]]}}
  - user: put it back
    expect: {after: {unmoved: [6], rests_on: [[6, 5]]}}
  - user: put the teddy by the mug and the blue lego on the green ones
    expect: {after: {next_to: [[8, 7]], rests_on: [[3, 6]]}}
