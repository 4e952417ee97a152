version: 1
description: "Voice: gamer. Tops off each tower and back, builds a three-block tower in a given order, counts towers, asks what's under."
scene: {file: scenes/towers_behind2.json}
grounder: auto
policy: pomdp
turns:
  - user: take the top block off each tower and just put them on the table
    expect: {after: {on_table: [3, 5], rests_on: [[2, 1]], unmoved: [1, 2, 4]}}
  - user: lol jk put them both back
    expect: {after: {rests_on: [[3, 2], [5, 4]], unmoved: [3, 5]}}
  - user: build a tower out of the black, orange and pink ones. black at the bottom, pink on top
    expect: {after: {on_table: [7], rests_on: [[6, 7], [8, 6]], unmoved: [1, 2, 3, 4, 5]}}
  - user: how many towers are there now
    expect: {says: "3"}
  - user: whats right under the pink one
    expect: {says: "orange"}
