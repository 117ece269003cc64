# `kmfbench tune fair --trials 40 --per world` on studies/fair.yaml (kmf, broyden, kmf-paper; 40 trials each)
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
per: world
storage: SQLite (tune.db in the output folder of `kmfbench tune fair --trials 40 --per world`)
commit: 8b38b549fe812366b5418d95aec58b639766e18b
interrupted: false
controllers:
  kmf:
    preset: kmf
    per: world
    values:
      kinematic:
        params:
          step: 0.29911075481165683
          explore:
            delta: 0.06924171311782476
          fit:
            proximal: 9.389339308733781
          damping:
            action: 0.01790763412197074
            posture: 0.0060593552425141535
        objective: 16.666667
        objective_at_preset: 17.645833
        trials: 40
        episodes_per_trial: 48
      nuisances:
        params:
          step: 0.32008882330157523
          explore:
            delta: 0.07721084638243707
          fit:
            proximal: 3.3269682666459297
          damping:
            action: 0.016806118531915073
            posture: 0.007623322185260613
        objective: 17.354167
        objective_at_preset: 19.458333
        trials: 40
        episodes_per_trial: 48
      physics:
        params:
          step: 0.2667238525141142
          explore:
            delta: 0.07451126970733145
          fit:
            proximal: 1.8872002877151997
          damping:
            action: 0.016100382533993752
            posture: 0.0038508455015939243
        objective: 16.604167
        objective_at_preset: 17.729167
        trials: 40
        episodes_per_trial: 48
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
    per: world
    values:
      kinematic:
        params:
          step: 0.10593558610491495
          damping: 0.05954717687542599
          probe: 0.0931047131651319
          alpha: 0.7848737099871237
        objective: 32.1875
        objective_at_preset: 47.020833
        trials: 40
        episodes_per_trial: 48
      nuisances:
        params:
          step: 0.2547353550983709
          damping: 0.07111137468516712
          probe: 0.023395287623195708
          alpha: 0.9335460658781883
        objective: 31.395833
        objective_at_preset: 43.541667
        trials: 40
        episodes_per_trial: 48
      physics:
        params:
          step: 0.1702861667695959
          damping: 0.11897528960267949
          probe: 0.006203555686333363
          alpha: 0.6434469058475902
        objective: 36.416667
        objective_at_preset: 43.25
        trials: 40
        episodes_per_trial: 48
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
    per: world
    values:
      kinematic:
        params:
          step: 0.3075016002031939
          explore:
            delta: 0.010262403482341226
        objective: 139.333333
        objective_at_preset: 172.708333
        trials: 40
        episodes_per_trial: 48
      nuisances:
        params:
          step: 0.2067277443909935
          explore:
            delta: 0.0303461819169765
        objective: 164.583333
        objective_at_preset: 180.208333
        trials: 40
        episodes_per_trial: 48
      physics:
        params:
          step: 0.2804689286760439
          explore:
            delta: 0.018982288778170268
        objective: 125.229167
        objective_at_preset: 154.270833
        trials: 40
        episodes_per_trial: 48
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
