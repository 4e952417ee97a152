version: 1
description: "left user, terse: take the right tower apart, rebuild elsewhere"
scene: {file: ../scenes/towers_left.json}
grounder: auto
policy: pomdp
turns:
  - user: "take the tower on the right apart, all of them on the table"
    expect: {"after": {"on_table": [1, 2, 3], "rests_on": [[5, 4]], "held": null}}
  - user: "small yellow on the white block"
    expect: {"places": {"object": 5, "onto": 8}, "after": {"on_table": [4]}}
  - user: "big yellow next to purple"
    expect: {"after": {"next_to": [[4, 6]], "on_table": [4]}}
  - user: "whats on the white block"
    expect: {"says": "yellow"}
  - user: "orange on purple, then red on orange"
    expect: {"after": {"rests_on": [[7, 6], [2, 7]], "held": null}}
