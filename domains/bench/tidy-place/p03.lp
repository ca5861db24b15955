% s3o bench generate: family tidy-place, seed 0, sizes 3,4,5,6,8,10,12,16,20,30, per-size 2
% ASP problem (events, clingo 5) written by s3o (s3o_compile.emit)
% scene: tidy-n04-o04-p1-c0-s404  sha256: 0000000000000000000000000000000000000000000000000000000000000000
% partition rank: 1  locations: 4  goal objects: 4
% costs: integer tenths of a second; pickup cost 50
% parameters: delta=5.0, gamma=20.0, seed=404, speed=0.4
% 4 events, capacity None, drop-off None
event(d(o_obj01)).
entry(d(o_obj01),l_loc01).
exit(d(o_obj01),l_loc01).
manipulation_cost(d(o_obj01),100).
event(c(o_obj02)).
pickup(c(o_obj02)).
entry(c(o_obj02),l_loc02).
exit(c(o_obj02),l_loc02).
manipulation_cost(c(o_obj02),50).
event(c(o_obj03)).
pickup(c(o_obj03)).
entry(c(o_obj03),l_loc03).
exit(c(o_obj03),l_loc03).
manipulation_cost(c(o_obj03),50).
event(c(o_obj04)).
pickup(c(o_obj04)).
entry(c(o_obj04),l_loc03).
exit(c(o_obj04),l_loc03).
manipulation_cost(c(o_obj04),50).
bound(477).
end_regret(c(o_obj02),0).
end_regret(c(o_obj03),19).
end_regret(c(o_obj04),0).
end_regret(d(o_obj01),0).
end_regret(s,19).
regret(c(o_obj02),c(o_obj03),297).
regret(c(o_obj02),c(o_obj04),278).
regret(c(o_obj02),d(o_obj01),6).
regret(c(o_obj03),c(o_obj02),65).
regret(c(o_obj03),c(o_obj04),0).
regret(c(o_obj03),d(o_obj01),46).
regret(c(o_obj04),c(o_obj02),46).
regret(c(o_obj04),c(o_obj03),0).
regret(c(o_obj04),d(o_obj01),27).
regret(d(o_obj01),c(o_obj02),0).
regret(d(o_obj01),c(o_obj03),272).
regret(d(o_obj01),c(o_obj04),253).
regret(s,c(o_obj02),0).
regret(s,c(o_obj03),287).
regret(s,c(o_obj04),268).
regret(s,d(o_obj01),0).
