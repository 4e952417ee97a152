version: 1
description: busy parent tidying a blocks table in quick compound commands (user in front)
scene: {file: scenes/s9_rows_front.json}
grounder: auto
policy: pomdp
turns:
  - user: "ok quick one - red block on the yellow one, then the blue one on top of that"
    expect: {after: {rests_on: [[1, 4], [2, 1]], unmoved: [4, 3]}}
  - user: "how many green blocks are there altogether?"
    expect: {says: "4"}
  - user: "stack the middle green at the back on the left green at the back, and then the right one on top of both"
    expect: {after: {rests_on: [[6, 5], [7, 6]], unmoved: [5]}}
  - user: "actually the blue one was fine where it was, put it back"
    expect: {places: {object: 2, near: [0.62, -0.05]}, after: {rests_on: [[1, 4]], on_table: [2, 4]}}
  - user: "and give me the green one that's still in the front row"
    expect: {after: {moved: [3], unmoved: [5, 4]}}
