version: 1
description: "front user, terse: swap, move and put back, count a row"
scene: {file: ../scenes/rows_front.json}
grounder: auto
policy: pomdp
turns:
  - user: "swap blue and yellow"
    expect: {"after": {"in_front_of": [[8, 4]], "moved": [4, 8], "unmoved": [1, 2, 3, 5, 6, 7, 9], "held": null}}
  - user: "middle green one onto the big red"
    expect: {"places": {"object": 6, "onto": 1}, "after": {"rests_on": [[6, 1]], "unmoved": [5, 7]}}
  - user: "put it back"
    expect: {"places": {"object": 6, "near": [0.4, -0.07]}, "after": {"on_table": [6, 1]}}
  - user: "how many blocks in the front row"
    expect: {"says": "4"}
  - user: "small red one and the blue one in the bowl"
    expect: {"after": {"rests_on": [[3, 9], [4, 9]], "unmoved": [1, 2, 5, 7]}}
  - user: "other 2 reds on top of each other, large at bottom"
    expect: {"after": {"rests_on": [[2, 1]], "held": null}}
