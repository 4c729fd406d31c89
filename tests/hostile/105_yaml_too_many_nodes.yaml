name: msd
assumptions: [<<<200001*0,>>>0]
