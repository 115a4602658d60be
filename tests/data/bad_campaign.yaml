name: bad
scenario: ../../tools/scenarios/small_3.yaml
seeds: 10
random:
  count: [1, 2]
  between_s: [10, 100]
  actions: [kill, meteor]
