version: 1
description: mechanic voice, numbered blocks and cans (user at the robot's left); stack by label, what's on, both balls in the bowl, hand me, set it down by
scene: {file: scenes/s10_workshop_left.json}
grounder: auto
policy: pomdp
turns:
  - user: grab block 3 and stack it on block 1, then block 4 on top of 3
    expect: {places: [{object: 3, onto: 1}, {object: 4, onto: 3}], after: {rests_on: [[3, 1], [4, 3]], unmoved: [1, 2, 5, 6, 7, 8, 9, 10], held: null}}
  - user: whats sitting on block 1 now
    expect: {asks: false, says: "3"}
  - user: both balls in the bowl, cheers
    expect: {after: {rests_on: [[8, 7], [9, 7]], unmoved: [7], held: null}}
  - user: grab the bmw can and give it to me
    expect: {asks: false, after: {moved: [5], unmoved: [6]}}
  - user: actually just set it down near me, right by the audi
    expect: {after: {next_to: [[5, 6]], unmoved: [6], held: null}}
