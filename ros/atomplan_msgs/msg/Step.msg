# A plan step: an action and its objects, and the step as Atomese.
string action
string[] args
string atomese
