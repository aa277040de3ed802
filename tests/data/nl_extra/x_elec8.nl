g3 1 1 0	# problem unknown
 24 8 1 0 8 	# vars, constraints, objectives, ranges, eqns
 8 1 0 0 0 0	# nonlinear constrs, objs; ccons: lin, nonlin, nd, nzlb
 0 0	# network constraints: nonlinear, linear
 24 24 24 	# nonlinear vars in constraints, objectives, both
 0 0 0 1	# linear network variables; functions; arith, flags
 0 0 0 0 0 	# discrete variables: binary, integer, nonlinear (b,c,o)
 24 24 	# nonzeros in Jacobian, obj. gradient
 0 0	# max name lengths: constraints, variables
 0 0 0 0 0	# common exprs: b,c,o,c1,o1
C0
o54
3
o5
v0
n2
o5
v1
n2
o5
v2
n2
C1
o54
3
o5
v3
n2
o5
v4
n2
o5
v5
n2
C2
o54
3
o5
v6
n2
o5
v7
n2
o5
v8
n2
C3
o54
3
o5
v9
n2
o5
v10
n2
o5
v11
n2
C4
o54
3
o5
v12
n2
o5
v13
n2
o5
v14
n2
C5
o54
3
o5
v15
n2
o5
v16
n2
o5
v17
n2
C6
o54
3
o5
v18
n2
o5
v19
n2
o5
v20
n2
C7
o54
3
o5
v21
n2
o5
v22
n2
o5
v23
n2
O0 0
o54
28
o3
n1
o39
o54
3
o5
o0
v0
o2
n-1
v3
n2
o5
o0
v1
o2
n-1
v4
n2
o5
o0
v2
o2
n-1
v5
n2
o3
n1
o39
o54
3
o5
o0
v0
o2
n-1
v6
n2
o5
o0
v1
o2
n-1
v7
n2
o5
o0
v2
o2
n-1
v8
n2
o3
n1
o39
o54
3
o5
o0
v0
o2
n-1
v9
n2
o5
o0
v1
o2
n-1
v10
n2
o5
o0
v2
o2
n-1
v11
n2
o3
n1
o39
o54
3
o5
o0
v0
o2
n-1
v12
n2
o5
o0
v1
o2
n-1
v13
n2
o5
o0
v2
o2
n-1
v14
n2
o3
n1
o39
o54
3
o5
o0
v0
o2
n-1
v15
n2
o5
o0
v1
o2
n-1
v16
n2
o5
o0
v2
o2
n-1
v17
n2
o3
n1
o39
o54
3
o5
o0
v0
o2
n-1
v18
n2
o5
o0
v1
o2
n-1
v19
n2
o5
o0
v2
o2
n-1
v20
n2
o3
n1
o39
o54
3
o5
o0
v0
o2
n-1
v21
n2
o5
o0
v1
o2
n-1
v22
n2
o5
o0
v2
o2
n-1
v23
n2
o3
n1
o39
o54
3
o5
o0
v3
o2
n-1
v6
n2
o5
o0
v4
o2
n-1
v7
n2
o5
o0
v5
o2
n-1
v8
n2
o3
n1
o39
o54
3
o5
o0
v3
o2
n-1
v9
n2
o5
o0
v4
o2
n-1
v10
n2
o5
o0
v5
o2
n-1
v11
n2
o3
n1
o39
o54
3
o5
o0
v3
o2
n-1
v12
n2
o5
o0
v4
o2
n-1
v13
n2
o5
o0
v5
o2
n-1
v14
n2
o3
n1
o39
o54
3
o5
o0
v3
o2
n-1
v15
n2
o5
o0
v4
o2
n-1
v16
n2
o5
o0
v5
o2
n-1
v17
n2
o3
n1
o39
o54
3
o5
o0
v3
o2
n-1
v18
n2
o5
o0
v4
o2
n-1
v19
n2
o5
o0
v5
o2
n-1
v20
n2
o3
n1
o39
o54
3
o5
o0
v3
o2
n-1
v21
n2
o5
o0
v4
o2
n-1
v22
n2
o5
o0
v5
o2
n-1
v23
n2
o3
n1
o39
o54
3
o5
o0
v6
o2
n-1
v9
n2
o5
o0
v7
o2
n-1
v10
n2
o5
o0
v8
o2
n-1
v11
n2
o3
n1
o39
o54
3
o5
o0
v6
o2
n-1
v12
n2
o5
o0
v7
o2
n-1
v13
n2
o5
o0
v8
o2
n-1
v14
n2
o3
n1
o39
o54
3
o5
o0
v6
o2
n-1
v15
n2
o5
o0
v7
o2
n-1
v16
n2
o5
o0
v8
o2
n-1
v17
n2
o3
n1
o39
o54
3
o5
o0
v6
o2
n-1
v18
n2
o5
o0
v7
o2
n-1
v19
n2
o5
o0
v8
o2
n-1
v20
n2
o3
n1
o39
o54
3
o5
o0
v6
o2
n-1
v21
n2
o5
o0
v7
o2
n-1
v22
n2
o5
o0
v8
o2
n-1
v23
n2
o3
n1
o39
o54
3
o5
o0
v9
o2
n-1
v12
n2
o5
o0
v10
o2
n-1
v13
n2
o5
o0
v11
o2
n-1
v14
n2
o3
n1
o39
o54
3
o5
o0
v9
o2
n-1
v15
n2
o5
o0
v10
o2
n-1
v16
n2
o5
o0
v11
o2
n-1
v17
n2
o3
n1
o39
o54
3
o5
o0
v9
o2
n-1
v18
n2
o5
o0
v10
o2
n-1
v19
n2
o5
o0
v11
o2
n-1
v20
n2
o3
n1
o39
o54
3
o5
o0
v9
o2
n-1
v21
n2
o5
o0
v10
o2
n-1
v22
n2
o5
o0
v11
o2
n-1
v23
n2
o3
n1
o39
o54
3
o5
o0
v12
o2
n-1
v15
n2
o5
o0
v13
o2
n-1
v16
n2
o5
o0
v14
o2
n-1
v17
n2
o3
n1
o39
o54
3
o5
o0
v12
o2
n-1
v18
n2
o5
o0
v13
o2
n-1
v19
n2
o5
o0
v14
o2
n-1
v20
n2
o3
n1
o39
o54
3
o5
o0
v12
o2
n-1
v21
n2
o5
o0
v13
o2
n-1
v22
n2
o5
o0
v14
o2
n-1
v23
n2
o3
n1
o39
o54
3
o5
o0
v15
o2
n-1
v18
n2
o5
o0
v16
o2
n-1
v19
n2
o5
o0
v17
o2
n-1
v20
n2
o3
n1
o39
o54
3
o5
o0
v15
o2
n-1
v21
n2
o5
o0
v16
o2
n-1
v22
n2
o5
o0
v17
o2
n-1
v23
n2
o3
n1
o39
o54
3
o5
o0
v18
o2
n-1
v21
n2
o5
o0
v19
o2
n-1
v22
n2
o5
o0
v20
o2
n-1
v23
n2
x24
0 -0.3569771731011224
1 0.32702033252495366
2 0.875
3 0.06824668448324298
4 -0.7776357695329124
5 0.625
6 0.5640379200352061
7 0.7356875863859321
8 0.3749999999999999
9 -0.9769901230486042
10 -0.17281579634244423
11 0.12499999999999989
12 0.8371375040503454
13 -0.5325183558454657
14 -0.12499999999999999
15 -0.2406596316567426
16 0.8952418341938904
17 -0.375
18 -0.35979543084784643
19 -0.6927642080398009
20 -0.625
21 0.45474696717515894
22 0.16607286306014882
23 -0.875
r
4 1
4 1
4 1
4 1
4 1
4 1
4 1
4 1
b
3
3
3
3
3
3
3
3
3
3
3
3
3
3
3
3
3
3
3
3
3
3
3
3
k23
1
2
3
4
5
6
7
8
9
10
11
12
13
14
15
16
17
18
19
20
21
22
23
J0 3
0 0
1 0
2 0
J1 3
3 0
4 0
5 0
J2 3
6 0
7 0
8 0
J3 3
9 0
10 0
11 0
J4 3
12 0
13 0
14 0
J5 3
15 0
16 0
17 0
J6 3
18 0
19 0
20 0
J7 3
21 0
22 0
23 0
G0 24
0 0
1 0
2 0
3 0
4 0
5 0
6 0
7 0
8 0
9 0
10 0
11 0
12 0
13 0
14 0
15 0
16 0
17 0
18 0
19 0
20 0
21 0
22 0
23 0
