version: 1
description: "left user: question about a tower, move blocks between towers"
scene: {file: ../scenes/towers_left.json}
grounder: auto
policy: pomdp
turns:
  - user: "what's sitting on top of the red block?"
    expect: {"says": "green", "after": {"unmoved": [1, 2, 3, 4, 5]}}
  - user: "ok take that green block off and put it on the yellow tower"
    expect: {"places": {"object": 3, "onto": 5}, "after": {"rests_on": [[3, 5], [5, 4], [2, 1]]}}
  - user: "how many blocks are in the tallest stack now?"
    expect: {"says": "3"}
  - user: "put the purple one and then the orange one on the other tower"
    expect: {"places": [{"object": 6, "onto": 2}, {"object": 7, "onto": 6}], "after": {"rests_on": [[6, 2], [7, 6]]}}
  - user: "and finally stick the black lego on the white block"
    expect: {"places": {"object": 9, "onto": 8}}
