# error class: fracti
 ,0]]5sim2
  seed: 1.5
