version: 1
description: >
  "do the same with X" repeats the last command's verb and destination on X; "hand me X" and
  "put it down near me" put an object on a free spot at the person's edge of the reach.
scene: {file: scenes/plans_blocks.json}
grounder: auto
policy: pomdp
turns:
  - user: put the yellow block next to the mug
    expect: {picks: 7, after: {next_to: [[7, 9]], held: null}}
  - user: do the same with the blue block
    expect: {picks: 4, after: {next_to: [[7, 9], [4, 9]], held: null}}
  - user: hand me the large red block
    expect: {picks: 1, after: {moved: [1], in_front_of: [[1, 9]], held: null}}
  - user: pick up the medium red block
    expect: {picks: 2}
  - user: put it down near me
    expect: {says: "in front of you", after: {in_front_of: [[2, 9]], held: null}}
