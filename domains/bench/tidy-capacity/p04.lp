% s3o bench generate: family tidy-capacity, seed 0, sizes 3,4,5,6,8,10,12,16,20,30, per-size 2
% ASP problem (events, clingo 5) written by s3o (s3o_compile.emit)
% scene: tidy-n04-o04-p0-c3-s10412  sha256: 0000000000000000000000000000000000000000000000000000000000000000
% partition rank: 1  locations: 4  goal objects: 4
% costs: integer tenths of a second; pickup cost 50
% parameters: delta=5.0, gamma=20.0, seed=10412, speed=0.4
% 4 events, capacity 3, drop-off loc03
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
entry(c(o_obj03),l_loc03).
exit(c(o_obj03),l_loc03).
manipulation_cost(c(o_obj03),50).
event(c(o_obj04)).
pickup(c(o_obj04)).
entry(c(o_obj04),l_loc02).
exit(c(o_obj04),l_loc02).
manipulation_cost(c(o_obj04),50).
capacity(3).
bound(694).
end_regret(c(o_obj01),0).
end_regret(c(o_obj02),160).
end_regret(c(o_obj03),0).
end_regret(c(o_obj04),160).
end_regret(s,160).
regret(c(o_obj01),c(o_obj02),122).
regret(c(o_obj01),c(o_obj03),30).
regret(c(o_obj01),c(o_obj04),122).
regret(c(o_obj02),c(o_obj01),0).
regret(c(o_obj02),c(o_obj03),109).
regret(c(o_obj02),c(o_obj04),0).
regret(c(o_obj03),c(o_obj01),0).
regret(c(o_obj03),c(o_obj02),201).
regret(c(o_obj03),c(o_obj04),201).
regret(c(o_obj04),c(o_obj01),0).
regret(c(o_obj04),c(o_obj02),0).
regret(c(o_obj04),c(o_obj03),109).
regret(s,c(o_obj01),117).
regret(s,c(o_obj02),318).
regret(s,c(o_obj03),0).
regret(s,c(o_obj04),318).
unload_extra(c(o_obj01),c(o_obj02),571).
unload_extra(c(o_obj01),c(o_obj03),50).
unload_extra(c(o_obj01),c(o_obj04),571).
unload_extra(c(o_obj02),c(o_obj01),571).
unload_extra(c(o_obj02),c(o_obj03),50).
unload_extra(c(o_obj02),c(o_obj04),772).
unload_extra(c(o_obj03),c(o_obj01),50).
unload_extra(c(o_obj03),c(o_obj02),50).
unload_extra(c(o_obj03),c(o_obj04),50).
unload_extra(c(o_obj04),c(o_obj01),571).
unload_extra(c(o_obj04),c(o_obj02),772).
unload_extra(c(o_obj04),c(o_obj03),50).
unload_extra(s,c(o_obj01),345).
unload_extra(s,c(o_obj02),345).
unload_extra(s,c(o_obj03),50).
unload_extra(s,c(o_obj04),345).
