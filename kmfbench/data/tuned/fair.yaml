# kmfbench tune fair --trials 40 --seed 0 (docs/tuning.md): the tuned parameters of studies/fair.yaml
study: fair
split:
  robots:
  - kmf9
  - panda
  - tdcr2
  seed: 1
  count: 20
objective: the mean over the tuning split's episodes of the steps to success, a failure
  counted as twice the budget
budget: 150
sampler:
  name: TPESampler
  seed: 0
trials_per_controller: 40
storage: 'two SQLite storages, one per process: kmf and kmf-paper in one, broyden
  and screws in the other (kmfbench tune fair --trials 40, the controllers split between
  two runs of the same study, split and seed)'
commit: 8731f0e1f1706c18b1cf1fa61b647456bbca6cb5
interrupted: false
controllers:
  kmf:
    preset: kmf
    params:
      step: 0.22516030206345222
      explore:
        delta: 0.10401019507149661
      fit:
        proximal: 14.895411804951358
      damping:
        action: 0.01437192868876163
        posture: 0.005203052539993941
    objective: 16.908333
    objective_at_preset: 17.45
    trials: 40
    episodes_per_trial: 120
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
      step: 0.2688477467961658
      damping: 0.12896635941458393
      probe: 0.015715490437213212
      alpha: 0.6853717748363568
    objective: 34.608333
    objective_at_preset: 40.691667
    trials: 40
    episodes_per_trial: 120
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
  screws:
    preset: screws
    params:
      step: 0.16241248536127617
      delta: 0.010651187503748367
      max_action: 0.4909191963332944
    objective: 11.041667
    objective_at_preset: 15.616667
    trials: 40
    episodes_per_trial: 120
    space:
      step:
        low: 0.05
        high: 0.4
        log: true
      delta:
        low: 0.01
        high: 0.2
        log: true
      max_action:
        low: 0.05
        high: 0.5
        log: true
    note: null
  kmf-paper:
    preset: kmf-paper
    params:
      step: 0.27070887286121453
      explore:
        delta: 0.014700175623686628
    objective: 130.1
    objective_at_preset: 162.383333
    trials: 40
    episodes_per_trial: 120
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
