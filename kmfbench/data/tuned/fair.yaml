# `kmfbench tune fair --trials 40` on studies/fair.yaml (kmf, broyden, kmf-paper; 40 trials each)
study: fair
split:
  robots:
  - kmf9
  - panda
  - tdcr2
  seed: 1
  count: 8
objective: the mean over the tuning split's episodes of the steps to success, a failure
  counted as twice the budget
budget: 150
sampler:
  name: TPESampler
  seed: 0
trials_per_controller: 40
per: null
storage: SQLite (tune.db in the output folder of `kmfbench tune fair --trials 40`)
commit: 8b38b549fe812366b5418d95aec58b639766e18b
interrupted: false
controllers:
  kmf:
    preset: kmf
    params:
      step: 0.22034565166457726
      explore:
        delta: 0.10036287353896495
      fit:
        proximal: 1.1898820033170547
      damping:
        action: 0.020049571545648202
        posture: 0.0033902352820465603
    objective: 17.194444
    objective_at_preset: 18.277778
    trials: 40
    episodes_per_trial: 144
    space:
      step:
        low: 0.05
        high: 0.4
        log: true
      explore.delta:
        low: 0.01
        high: 0.2
        log: true
      fit.proximal:
        low: 0.3
        high: 30.0
        log: true
      damping.action:
        low: 0.001
        high: 0.1
        log: true
      damping.posture:
        low: 0.002
        high: 0.2
        log: true
    note: null
  broyden:
    preset: broyden
    params:
      step: 0.3680196200665664
      damping: 0.0926232445180097
      probe: 0.09293517588961571
      alpha: 0.9057250094478239
    objective: 36.048611
    objective_at_preset: 44.604167
    trials: 40
    episodes_per_trial: 144
    space:
      step:
        low: 0.05
        high: 0.4
        log: true
      damping:
        low: 0.01
        high: 1.0
        log: true
      probe:
        low: 0.005
        high: 0.1
        log: true
      alpha:
        low: 0.2
        high: 1.0
        log: false
    note: null
  kmf-paper:
    preset: kmf-paper
    params:
      step: 0.2980320682278205
      explore:
        delta: 0.026871388717614558
    objective: 147.090278
    objective_at_preset: 169.0625
    trials: 40
    episodes_per_trial: 144
    space:
      step:
        low: 0.05
        high: 0.4
        log: true
      explore.delta:
        low: 0.01
        high: 0.2
        log: true
    note: null
