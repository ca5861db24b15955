% ASP domain (events, clingo 5) written by s3o (s3o_compile.emit)
% scene: tidy-home  sha256: e3409352cfd19230c2a7425257a7b3d498d20d38fc499dd9c497480ef2e262d9
% partition rank: 3  locations: 5  goal objects: 4
% costs: integer tenths of a second; pickup cost 50
% parameters: K=5, budget_s=300.0, delta=5.0, gamma=20.0, generations=20, lambda=150.0, nav_noise_sigma=0.177, samples_per_sequence=200
% run: clingo domain.lp problem.lp
% events: c(O) pick up O, d(O) deliver O (pick, carry, place)
% --- a Hamiltonian path from the start over every event, ending anywhere ---
node(s).
node(E) :- event(E).
{ next(A,B) : node(A), A != B } = 1 :- event(B).
{ next(A,B) : event(B), A != B ; last(A) } = 1 :- node(A).
reach(s).
reach(B) :- reach(A), next(A,B).
:- event(E), not reach(E).

% --- an optional unload at the drop-off between two events (the gripper is empty there) ---
{ unload(A,B) } :- next(A,B), unload_extra(A,B,_).

% --- the bin, by trips: the events between two unloads form a trip of at most C pickups
% (a cardinality constraint per trip propagates far better than a fill level along the path) ---
npickup(N) :- N = #count { E : pickup(E) }.
ntrips(N) :- npickup(N), unload_extra(_,_,_).
ntrips(1) :- not unload_extra(_,_,_).
tripn(1..N) :- ntrips(N).
1 { trip(E,T) : tripn(T) } 1 :- event(E).
trip(s,1).
:- next(A,B), not unload(A,B), trip(A,T), not trip(B,T).
:- next(A,B), unload(A,B), trip(A,T), not trip(B,T+1).
:- capacity(C), tripn(T), #count { E : trip(E,T), pickup(E) } > C.
% implied: at least ceil(N/C) - 1 unloads
:- capacity(C), npickup(N), N > C, #count { A,B : unload(A,B) } < (N + C - 1) / C - 1.

% --- pickups at one location are interchangeable: take consecutive ones in id order ---
:- next(A,B), pickup(A), pickup(B), exit(A,L), entry(B,L), A > B.

% --- cost = lower bound + regrets of the legs + unload detours + manipulations ---
#minimize { R,A,B : next(A,B), regret(A,B,R) }.
#minimize { R,A,end : last(A), end_regret(A,R) }.
% every plan makes at least ceil(N/C) - 1 unloads: their cheapest possible detour is charged up
% front and only the excess per unload is left to the search (the sum is unchanged), so
% branch-and-bound prunes before the unloads are chosen (measured: 12 pickups with capacity 3
% proven in 10-23 s instead of not within 40 s)
min_extra(M) :- M = #min { X,A,B : unload_extra(A,B,X) }, unload_extra(_,_,_).
umin(U) :- capacity(C), npickup(N), N > C, U = (N + C - 1) / C - 1.
umin(0) :- not umin_pos.
umin_pos :- capacity(C), npickup(N), N > C.
nunloads(K) :- K = #count { A,B : unload(A,B) }.
#minimize { X-M,A,B,unload : unload(A,B), unload_extra(A,B,X), min_extra(M) }.
#minimize { M*U,unload_floor : min_extra(M), umin(U) }.
#minimize { M,I,unload_more : min_extra(M), umin(U), nunloads(K), I = U+1..K }.
#minimize { K,bound : bound(K) }.
#minimize { D,E,manipulate : event(E), manipulation_cost(E,D) }.
#heuristic next(A,B) : regret(A,B,0). [1,true]
#heuristic unload(A,B) : unload_extra(A,B,_). [1,false]

% --- the plan: order(E,N) = E is the N-th event (the start is 0); the legs between events
% are the shortest walks of the travel matrix (via/5 where a leg is indirect) ---
nevents(T) :- T = #count { E : event(E) }.
order(s,0).
order(B,N+1) :- order(A,N), next(A,B), nevents(T), N < T.
#show order/2.
#show unload/2.
#defined via/5.
#defined capacity/1.
#defined unload_extra/3.
#defined pickup/1.
