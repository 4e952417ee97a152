version: 1
description: teacher voice, blocks row and tower (user in front); swap in a row, count a tower, two-step restack, what is under, put both back
scene: {file: scenes/s10_blocks_front.json}
grounder: auto
policy: pomdp
turns:
  - user: Please swap the blue block and the yellow block in the row.
    expect: {after: {left_of: [[1, 4], [4, 3], [3, 2]], moved: [2, 4], unmoved: [1, 3, 5, 6, 7, 8, 9, 10], held: null}}
  - user: Now, class, how many blocks are in the tower?
    expect: {asks: false, says: "3"}
  - user: Take the orange block off the top of the tower and put it on the red block at the left end of the row, then put the black one on top of it.
    expect: {places: [{object: 7, onto: 1}, {object: 6, onto: 7}], after: {rests_on: [[7, 1], [6, 7]], unmoved: [1, 5, 10], held: null}}
  - user: What is directly underneath the black block now?
    expect: {asks: false, says: orange}
  - user: Good. Put them both back where they were, please.
    expect: {after: {unmoved: [6, 7], rests_on: [[6, 5], [7, 6]], held: null}}
