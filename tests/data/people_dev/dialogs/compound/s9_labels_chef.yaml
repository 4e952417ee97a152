version: 1
description: terse chef-style orders using printed labels (user in front)
scene: {file: scenes/s9_labels_front.json}
grounder: auto
policy: pomdp
turns:
  - user: "A on 1, E on 2."
    expect: {after: {rests_on: [[1, 6], [5, 7]]}}
  - user: "D next to the mug. C too."
    expect: {after: {next_to: [[4, 8], [3, 8]], unmoved: [8]}}
  - user: "what colour's the block sitting on 2?"
    expect: {says: "white"}
  - user: "Give me B."
    expect: {after: {moved: [2], unmoved: [6, 7]}}
  - user: "A back."
    expect: {places: {object: 1, near: [0.56, -0.20]}}
