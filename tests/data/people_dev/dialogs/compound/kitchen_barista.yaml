version: 1
description: "Voice: busy cafe barista. Mugs lined up along the back in a set order, both cans into the bowl, hand over the bottle, what's in the bowl, put it back."
scene: {file: scenes/kitchen_behind.json}
grounder: auto
policy: pomdp
turns:
  - user: line the mugs up along the back, green, black, white from left to right
    expect: {after: {left_of: [[3, 2], [2, 1]], behind: [[1, 5], [2, 5], [3, 5]], on_table: [1, 2, 3], unmoved: [4, 5, 6, 7, 8]}}
  - user: both cans in the bowl thanks
    expect: {after: {rests_on: [[4, 7], [5, 7]], unmoved: [7]}}
  - user: hand me the bottle
    expect: {after: {in_front_of: [[6, 7]], moved: [6]}}
  - user: what's in the yellow bowl right now?
    expect: {says: "can"}
  - user: ok put the bottle back where it was
    expect: {after: {unmoved: [6], on_table: [6]}}
