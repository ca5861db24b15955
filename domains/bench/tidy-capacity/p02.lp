% s3o bench generate: family tidy-capacity, seed 0, sizes 3,4,5,6,8,10,12,16,20,30, per-size 2
% ASP problem (events, clingo 5) written by s3o (s3o_compile.emit)
% scene: tidy-n03-o03-p0-c3-s10311  sha256: 0000000000000000000000000000000000000000000000000000000000000000
% partition rank: 1  locations: 3  goal objects: 3
% costs: integer tenths of a second; pickup cost 50
% parameters: delta=5.0, gamma=20.0, seed=10311, speed=0.4
% 3 events, capacity 3, drop-off loc01
event(c(o_obj01)).
pickup(c(o_obj01)).
entry(c(o_obj01),l_loc01).
exit(c(o_obj01),l_loc01).
manipulation_cost(c(o_obj01),50).
event(c(o_obj02)).
pickup(c(o_obj02)).
entry(c(o_obj02),l_loc02).
exit(c(o_obj02),l_loc02).
manipulation_cost(c(o_obj02),50).
event(c(o_obj03)).
pickup(c(o_obj03)).
entry(c(o_obj03),l_loc01).
exit(c(o_obj03),l_loc01).
manipulation_cost(c(o_obj03),50).
capacity(3).
bound(453).
end_regret(c(o_obj01),149).
end_regret(c(o_obj02),0).
end_regret(c(o_obj03),149).
end_regret(s,0).
regret(c(o_obj01),c(o_obj02),0).
regret(c(o_obj01),c(o_obj03),0).
regret(c(o_obj02),c(o_obj01),155).
regret(c(o_obj02),c(o_obj03),155).
regret(c(o_obj03),c(o_obj01),0).
regret(c(o_obj03),c(o_obj02),0).
regret(s,c(o_obj01),201).
regret(s,c(o_obj02),0).
regret(s,c(o_obj03),201).
