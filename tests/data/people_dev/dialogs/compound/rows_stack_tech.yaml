version: 1
description: "Voice: terse lab tech. Sequenced stacking onto a block, count question, row end as destination, undo, swap."
scene: {file: scenes/rows_front2.json}
grounder: auto
policy: pomdp
turns:
  - user: put the red block from the front row on the black block, then the other red one on top of it
    expect: {after: {rests_on: [[1, 8], [5, 1]], held: null, unmoved: [8, 2, 3, 4, 6, 7]}}
  - user: how many blocks in that stack now
    expect: {says: "3"}
  - user: front row blue -> right-hand end of the back row
    expect: {after: {right_of: [[2, 8]], on_table: [2], moved: [2], unmoved: [3, 4, 6, 7, 8]}}
  - user: undo that
    expect: {after: {unmoved: [2], on_table: [2], rests_on: [[1, 8], [5, 1]]}}
  - user: now swap green and yellow, front row
    expect: {after: {right_of: [[3, 4]], on_table: [3, 4], in_front_of: [[3, 8], [4, 7]], moved: [3, 4], unmoved: [2, 6, 7]}}
