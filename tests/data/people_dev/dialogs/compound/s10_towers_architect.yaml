version: 1
description: architect voice, two towers and a row (user behind the robot); rebuild a row as an ordered tower, what is under, top of the new tower, put it back, tallest tower count
scene: {file: scenes/s10_towers_behind.json}
grounder: auto
policy: pomdp
turns:
  - user: "Take the whole row and rebuild it as one tower on the brown block: black at the bottom, then orange, then purple, pink on top."
    expect: {places: [{object: 6, onto: 10}, {object: 7, onto: 6}, {object: 8, onto: 7}, {object: 9, onto: 8}], after: {rests_on: [[6, 10], [7, 6], [8, 7], [9, 8]], unmoved: [1, 2, 3, 4, 5, 10], held: null}}
  - user: What's directly under the pink block now?
    expect: {asks: false, says: purple}
  - user: Good. Now the white block goes on top of the new tower.
    expect: {places: {object: 5, onto: 9}, after: {rests_on: [[5, 9], [9, 8]], held: null}}
  - user: Hmm, too tall. Put it back.
    expect: {after: {unmoved: [5], rests_on: [[5, 4]], held: null}}
  - user: How many blocks does the tallest tower have now?
    expect: {asks: false, says: "5"}
