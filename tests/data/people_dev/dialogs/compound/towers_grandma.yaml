version: 1
description: "Voice: chatty, polite grandmother. Moves between towers, asks what's under, counts a pile, puts a block back."
scene: {file: scenes/towers_behind2.json}
grounder: auto
policy: pomdp
turns:
  - user: Could you be a dear and take the green block off the tall tower and pop it on the short one?
    expect: {after: {rests_on: [[3, 5], [2, 1], [5, 4]], held: null, unmoved: [1, 2, 4, 5, 6, 7, 8]}}
  - user: Now what's sitting right under the green one?
    expect: {says: "white"}
  - user: Lovely. And put that little orange block on top of it all as well, please.
    expect: {after: {rests_on: [[6, 3], [3, 5]], unmoved: [7, 8]}}
  - user: How many blocks are in that pile now, love?
    expect: {says: "4"}
  - user: Oh no, I've changed my mind, put the orange one back where it was
    expect: {after: {unmoved: [6], on_table: [6], rests_on: [[3, 5]]}}
