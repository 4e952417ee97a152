version: 1
description: retired engineer builds a tower on the back row and swaps front blocks (user in front)
scene: {file: scenes/s9_rows_front.json}
grounder: auto
policy: pomdp
turns:
  - user: "Kindly take the yellow block from the right-hand end of the front row and set it on the middle green block at the back."
    expect: {places: {object: 4, onto: 6}, after: {rests_on: [[4, 6]], held: null}}
  - user: "Now do the same with the red block, on top of the yellow."
    expect: {after: {rests_on: [[1, 4], [4, 6]]}}
  - user: "How many blocks make up that tower now?"
    expect: {says: "3"}
  - user: "Right. Swap the blue block and the green block in the front row."
    expect: {after: {right_of: [[2, 3]], moved: [2, 3], unmoved: [5, 7]}}
  - user: "Then put the left-hand green block at the back onto the right-hand one."
    expect: {places: {object: 5, onto: 7}, after: {rests_on: [[5, 7]]}}
  - user: "Undo that last move, please."
    expect: {after: {on_table: [5, 7], rests_on: [[1, 4], [4, 6]]}}
