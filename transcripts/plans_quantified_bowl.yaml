version: 1
description: >
  Quantifiers: "all the green blocks" is a set, each one a real pick and place into the bowl
  (several objects fit in a bowl side by side); counting and "what's in" questions read the
  relation and move nothing.
scene: {file: scenes/plans_blocks.json}
grounder: auto
policy: pomdp
turns:
  - user: put all the green blocks in the bowl
    expect: {places: [{object: 5, onto: 8}, {object: 6, onto: 8}], after: {rests_on: [[5, 8], [6, 8]], held: null, unmoved: [1, 2, 3, 4, 7, 9]}}
  - user: how many blocks are in the bowl?
    expect: {says: "That's 2", after: {rests_on: [[5, 8], [6, 8]]}}
  - user: what's in the bowl?
    expect: {says: ["small green block (5)", "small green block (6)"]}
  - user: how many blocks are there?
    expect: {says: "That's 7"}
  - user: undo
    expect: {says: "whole command", after: {unmoved: [5, 6], on_table: [5, 6]}}
