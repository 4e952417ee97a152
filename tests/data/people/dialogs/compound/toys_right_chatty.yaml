version: 1
description: "right user, chatty: balls into bowl, swap ducks, teddy by the mug"
scene: {file: ../scenes/toys_right.json}
grounder: auto
policy: pomdp
turns:
  - user: "hi! could you put both balls in the blue bowl?"
    expect: {"after": {"rests_on": [[5, 4], [6, 4]], "unmoved": [1, 2, 3, 7, 8], "held": null}}
  - user: "thanks :) now swap the two ducks please"
    expect: {"after": {"right_of": [[2, 3]], "moved": [2, 3], "unmoved": [7, 8]}}
  - user: "put the teddy next to the white mug"
    expect: {"after": {"next_to": [[1, 7]], "unmoved": [7]}}
  - user: "could you put the little duck in the bowl too"
    expect: {"places": {"object": 3, "onto": 4}}
  - user: "how many things are in the bowl now?"
    expect: {"says": "3"}
