version: 1
description: "right user: swap within a column, put back, count to the left"
scene: {file: ../scenes/columns_right.json}
grounder: auto
policy: pomdp
turns:
  - user: "swap the green block with the far blue one"
    expect: {"after": {"behind": [[5, 6]], "moved": [5, 6], "unmoved": [1, 2, 3, 4], "held": null}}
  - user: "put the middle red block on the green one"
    expect: {"places": {"object": 2, "onto": 5}}
  - user: "put it back"
    expect: {"places": {"object": 2, "near": [0.4, -0.05]}}
  - user: "how many blocks are to the left of the green one?"
    expect: {"says": "3"}
  - user: "put the ball in front of the near blue block"
    expect: {"after": {"in_front_of": [[8, 4]], "moved": [8], "unmoved": [4]}}
