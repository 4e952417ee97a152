version: 1
description: "terse warehouse worker rearranging two block towers (user in front)"
scene: {file: scenes/towers.json}
grounder: auto
policy: pomdp
turns:
  - user: green off the left stack, onto the right stack
    expect: {places: {object: 3, onto: 5}, after: {rests_on: [[3, 5]], unmoved: [1, 2]}}
  - user: how many left in the left tower now
    expect: {says: "2"}
  - user: whats under the white one
    expect: {says: "yellow"}
  - user: orange block on the left tower, then purple on top of that
    expect: {after: {rests_on: [[6, 2], [7, 6]], held: null}}
  - user: put them both back
    expect: {after: {unmoved: [6, 7], on_table: [6, 7]}}
  - user: stack the brown block on the black one, then the green one on the brown
    expect: {after: {rests_on: [[9, 8], [3, 9]], unmoved: [8]}}
  - user: purple on the white one, orange on the purple, then hand me the blue one
    expect: {after: {rests_on: [[7, 5], [6, 7]], moved: [2], on_table: [2], held: null, unmoved: [1]}}
