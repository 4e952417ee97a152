version: 1
description: student (standing behind the robot) moving blocks between two towers and asking about them
scene: {file: scenes/towers_behind.json}
grounder: auto
policy: pomdp
turns:
  - user: take the yellow block off the left tower and put it on the right tower, then put the little red one on top of it
    expect:
      places: [{object: 3, onto: 5}, {object: 6, onto: 3}]
      after: {rests_on: [[3, 5], [6, 3], [5, 4], [2, 1]], held: null}
  - user: how many blocks are in the right tower now?
    expect: {says: "4", after: {rests_on: [[6, 3]]}}
  - user: and what's directly under the yellow one?
    expect: {says: "white", after: {rests_on: [[3, 5]]}}
  - user: move the two blocks nearest to me onto the left tower, blue first and then the orange one
    expect:
      places: [{object: 7, onto: 2}, {object: 8, onto: 7}]
      after: {rests_on: [[7, 2], [8, 7], [2, 1]], held: null}
  - user: grab the little green block and drop it on the left of the left tower
    expect:
      after: {left_of: [[9, 1]], on_table: [9], moved: [9], held: null}
