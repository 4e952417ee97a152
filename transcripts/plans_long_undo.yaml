version: 1
description: >
  A plan of more than 16 moves undoes as one command: 18 blocks in three rows, each colour
  lined up (along the back, the front and the middle), is said first and done; one undo takes back all 18 moves (the sim
  keeps 128 undo steps, a plan of up to 64 moves), a second undo the command before.
scene: {file: scenes/three_rows_18.json}
grounder: auto
policy: pomdp
turns:
  - user: put the leftmost red block on the leftmost blue block
    expect: {places: {object: 1, onto: 7}}
  - user: put the red blocks in a row along the back, then put the blue blocks in a row along the front, and then line up the green blocks in the middle
    expect: {says: "I'll make 18 moves", after: {held: null}}
  - user: undo
    expect: {says: "Undone the whole command (18 moves)", after: {rests_on: [[1, 7]], unmoved: [2, 3, 4, 5, 6, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18]}}
  - user: undo
    expect: {says: "Undone", after: {unmoved: [1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18]}}
