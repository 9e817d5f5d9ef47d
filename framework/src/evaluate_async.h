#pragma once
// Evaluations whose callbacks reach the calling thread, and evaluations on a thread of their own.
#include "texgraph/evaluate.h"

TEXGRAPH_BEGIN_NAMESPACE

// Evaluator::evaluate with options.callbacks_on_calling_thread: the evaluation runs on a helper thread
// while this one delivers its progress and node events.
EvalResult evaluate_delivering_callbacks(Evaluator& evaluator, const ResolvedGraph& graph,
                                         const EvalOptions& options);

TEXGRAPH_END_NAMESPACE  // namespace texgraph
