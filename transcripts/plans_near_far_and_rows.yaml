version: 1
description: >
  "the near red block", "the far blue block" are adjectives, not relations (the words after
  "the"); "the red block in the back row" names a member; "move the duck to the back row"
  puts it at the row's end, in its spacing. Two rows of three blocks, the user in front
  (the front row is nearest them, robot x 0.66).
scene: {file: scenes/two_rows.json}
grounder: auto
policy: pomdp
turns:
  - user: put the green block on the near red block and then put the far blue block in the bowl
    expect: {picks: [6, 5], after: {rests_on: [[6, 2], [5, 7]], held: null}}
  - user: undo
    expect: {says: "Undone the whole command (2 moves)", after: {unmoved: [1, 2, 3, 4, 5, 6, 7, 8]}}
  - user: put the red block in the back row next to the duck
    expect: {picks: 4, after: {next_to: [[4, 8]], unmoved: [1, 2, 3, 5, 6]}}
  - user: move the duck to the back row
    expect: {picks: 8, after: {moved: [8], unmoved: [5, 6], held: null}}
