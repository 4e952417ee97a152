version: 1
description: tired parent voice (terse, lowercase), labelled mugs and cans (user in front); next to each other, in front of, right of, undo, give me, hand me too
scene: {file: scenes/s10_mugs_front.json}
grounder: auto
policy: pomdp
turns:
  - user: mom and dad mugs next to each other pls
    expect: {after: {next_to: [[1, 2]], unmoved: [3, 4, 5], held: null}}
  - user: kim's mug goes in front of dad's
    expect: {after: {in_front_of: [[3, 2]], moved: [3], next_to: [[1, 2]], held: null}}
  - user: coke on the right of kim's mug
    expect: {after: {right_of: [[5, 3]], moved: [5], held: null}}
  - user: no wait. undo that
    expect: {after: {unmoved: [5], held: null}}
  - user: just give me the sprite
    expect: {asks: false, after: {moved: [4], unmoved: [5]}}
  - user: and hand me the orange ball too
    expect: {asks: false, after: {moved: [7]}}
