namespace Touchdown.Cli
{
    /// <summary>How each model is drawn: its colour, line dash and sample-point look (colour-blind-safe blue, orange, green).</summary>
    internal static class ModelStyle
    {
        public static string Color(MotionModel model)
        {
            switch (model)
            {
                case MotionModel.FixedStep: return "#1f5fbf";
                case MotionModel.Analytic: return "#e07000";
                default: return "#178a3c";
            }
        }

        /// <summary>The stroke attributes of the model's arc.</summary>
        public static string Stroke(MotionModel model)
        {
            string dash = model == MotionModel.FixedStep ? "" : model == MotionModel.Analytic ? " stroke-dasharray=\"8 4\"" : " stroke-dasharray=\"2 3\"";
            return "fill=\"none\" stroke=\"" + Color(model) + "\" stroke-width=\"2\" stroke-linejoin=\"round\"" + dash;
        }

        /// <summary>Radius of the sample dots (pixels): the models differ so coinciding samples stay distinguishable.</summary>
        public static double DotRadius(MotionModel model) =>
            model == MotionModel.FixedStep ? 1.9 : model == MotionModel.Analytic ? 2.6 : 3.4;

        /// <summary>Radius of the contact ring (pixels): nested, so rings at the same contact are all seen.</summary>
        public static double RingRadius(MotionModel model) =>
            model == MotionModel.FixedStep ? 4.5 : model == MotionModel.Analytic ? 7 : 9.5;

        /// <summary>Paper samples are hollow rings round the others' dots.</summary>
        public static string Dot(MotionModel model) => model == MotionModel.Paper
            ? "fill=\"none\" stroke=\"" + Color(model) + "\" stroke-width=\"1.2\""
            : "fill=\"" + Color(model) + "\"";
    }
}
