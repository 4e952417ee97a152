version: 1
description: >
  A command whose second step cannot be read moves nothing and names the words it could not
  read; the same steps said plainly then run. "take X off ... and stand it next to Y" is one plan.
scene: {file: scenes/phrasing_blocks.json}
grounder: auto
policy: pomdp
turns:
  - user: put the red can next to the white block and then frobnicate the blue can
    expect: {says: "'frobnicate'", after: {unmoved: [1, 2, 3, 4, 5, 6, 7, 8], held: null}}
  - user: put the red can next to the white block, then the blue block, put it on the orange block
    expect: {after: {next_to: [[7, 1]], rests_on: [[5, 6]], held: null}}
  - user: take the blue block off the orange one and stand it next to the blue can
    expect: {after: {next_to: [[5, 8]], on_table: [5, 6], held: null}}
