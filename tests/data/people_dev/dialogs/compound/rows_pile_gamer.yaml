version: 1
description: "Voice: teenage gamer, slangy. Piles the whole front row on one block in order, asks what's on top, then puts pieces back."
scene: {file: scenes/rows_front2.json}
grounder: auto
policy: pomdp
turns:
  - user: ok grab every block in the front row and pile em on the white one, go left to right
    expect: {after: {rests_on: [[1, 6], [2, 1], [3, 2], [4, 3]], held: null, unmoved: [5, 6, 7, 8]}}
  - user: whats at the very top of the pile rn
    expect: {says: "yellow"}
  - user: yoink the top one off and drop it next to the black block
    expect: {after: {next_to: [[4, 8]], on_table: [4], rests_on: [[3, 2], [2, 1], [1, 6]]}}
  - user: now put the green one back where it was
    expect: {after: {unmoved: [3], on_table: [3], rests_on: [[2, 1], [1, 6]]}}
  - user: and the blue one too
    expect: {after: {unmoved: [2], on_table: [2], rests_on: [[1, 6]]}}
