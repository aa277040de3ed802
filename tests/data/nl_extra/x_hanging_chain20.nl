g3 1 1 0	# problem unknown
 42 20 1 0 20 	# vars, constraints, objectives, ranges, eqns
 20 0 0 0 0 0	# nonlinear constrs, objs; ccons: lin, nonlin, nd, nzlb
 0 0	# network constraints: nonlinear, linear
 42 0 0 	# nonlinear vars in constraints, objectives, both
 0 0 0 1	# linear network variables; functions; arith, flags
 0 0 0 0 0 	# discrete variables: binary, integer, nonlinear (b,c,o)
 80 21 	# nonzeros in Jacobian, obj. gradient
 0 0	# max name lengths: constraints, variables
 0 0 0 0 0	# common exprs: b,c,o,c1,o1
C0
o0
o5
o0
v22
o2
n-1
v21
n2
o5
o0
v1
o2
n-1
v0
n2
C1
o0
o5
o0
v23
o2
n-1
v22
n2
o5
o0
v2
o2
n-1
v1
n2
C2
o0
o5
o0
v24
o2
n-1
v23
n2
o5
o0
v3
o2
n-1
v2
n2
C3
o0
o5
o0
v25
o2
n-1
v24
n2
o5
o0
v4
o2
n-1
v3
n2
C4
o0
o5
o0
v26
o2
n-1
v25
n2
o5
o0
v5
o2
n-1
v4
n2
C5
o0
o5
o0
v27
o2
n-1
v26
n2
o5
o0
v6
o2
n-1
v5
n2
C6
o0
o5
o0
v28
o2
n-1
v27
n2
o5
o0
v7
o2
n-1
v6
n2
C7
o0
o5
o0
v29
o2
n-1
v28
n2
o5
o0
v8
o2
n-1
v7
n2
C8
o0
o5
o0
v30
o2
n-1
v29
n2
o5
o0
v9
o2
n-1
v8
n2
C9
o0
o5
o0
v31
o2
n-1
v30
n2
o5
o0
v10
o2
n-1
v9
n2
C10
o0
o5
o0
v32
o2
n-1
v31
n2
o5
o0
v11
o2
n-1
v10
n2
C11
o0
o5
o0
v33
o2
n-1
v32
n2
o5
o0
v12
o2
n-1
v11
n2
C12
o0
o5
o0
v34
o2
n-1
v33
n2
o5
o0
v13
o2
n-1
v12
n2
C13
o0
o5
o0
v35
o2
n-1
v34
n2
o5
o0
v14
o2
n-1
v13
n2
C14
o0
o5
o0
v36
o2
n-1
v35
n2
o5
o0
v15
o2
n-1
v14
n2
C15
o0
o5
o0
v37
o2
n-1
v36
n2
o5
o0
v16
o2
n-1
v15
n2
C16
o0
o5
o0
v38
o2
n-1
v37
n2
o5
o0
v17
o2
n-1
v16
n2
C17
o0
o5
o0
v39
o2
n-1
v38
n2
o5
o0
v18
o2
n-1
v17
n2
C18
o0
o5
o0
v40
o2
n-1
v39
n2
o5
o0
v19
o2
n-1
v18
n2
C19
o0
o5
o0
v41
o2
n-1
v40
n2
o5
o0
v20
o2
n-1
v19
n2
O0 0
n0.0
x42
0 0.0
1 0.0
2 0.0
3 0.0
4 0.0
5 0.0
6 0.0
7 0.0
8 0.0
9 0.0
10 0.0
11 0.0
12 0.0
13 0.0
14 0.0
15 0.0
16 0.0
17 0.0
18 0.0
19 0.0
20 0.0
21 0.0
22 0.05
23 0.1
24 0.15
25 0.2
26 0.25
27 0.3
28 0.35
29 0.4
30 0.45
31 0.5
32 0.55
33 0.6
34 0.65
35 0.7
36 0.75
37 0.8
38 0.85
39 0.9
40 0.95
41 1.0
r
4 0.005625
4 0.005625
4 0.005625
4 0.005625
4 0.005625
4 0.005625
4 0.005625
4 0.005625
4 0.005625
4 0.005625
4 0.005625
4 0.005625
4 0.005625
4 0.005625
4 0.005625
4 0.005625
4 0.005625
4 0.005625
4 0.005625
4 0.005625
b
4 0.0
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
4 0.0
4 0.0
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
4 1.0
k41
1
3
5
7
9
11
13
15
17
19
21
23
25
27
29
31
33
35
37
39
40
41
43
45
47
49
51
53
55
57
59
61
63
65
67
69
71
73
75
77
79
J0 4
0 0
1 0
21 0
22 0
J1 4
1 0
2 0
22 0
23 0
J2 4
2 0
3 0
23 0
24 0
J3 4
3 0
4 0
24 0
25 0
J4 4
4 0
5 0
25 0
26 0
J5 4
5 0
6 0
26 0
27 0
J6 4
6 0
7 0
27 0
28 0
J7 4
7 0
8 0
28 0
29 0
J8 4
8 0
9 0
29 0
30 0
J9 4
9 0
10 0
30 0
31 0
J10 4
10 0
11 0
31 0
32 0
J11 4
11 0
12 0
32 0
33 0
J12 4
12 0
13 0
33 0
34 0
J13 4
13 0
14 0
34 0
35 0
J14 4
14 0
15 0
35 0
36 0
J15 4
15 0
16 0
36 0
37 0
J16 4
16 0
17 0
37 0
38 0
J17 4
17 0
18 0
38 0
39 0
J18 4
18 0
19 0
39 0
40 0
J19 4
19 0
20 0
40 0
41 0
G0 21
0 0.5
1 1.0
2 1.0
3 1.0
4 1.0
5 1.0
6 1.0
7 1.0
8 1.0
9 1.0
10 1.0
11 1.0
12 1.0
13 1.0
14 1.0
15 1.0
16 1.0
17 1.0
18 1.0
19 1.0
20 0.5
